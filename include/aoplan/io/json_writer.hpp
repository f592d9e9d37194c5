#pragma once
// Plans, counts and graphs as JSON for machines. Counts are written as JSON integers of any
// size (they pass 2^64 quickly), so they are formatted here rather than through a JSON library.

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "aoplan/and_or_graph.hpp"
#include "aoplan/cost_model.hpp"
#include "aoplan/model.hpp"
#include "aoplan/plan.hpp"
#include "aoplan/tree_counter.hpp"

namespace aoplan {

[[nodiscard]] nlohmann::json to_json(const Model& model, const TaskStep& step);
// The faulty part's id, or an array of ids when there are several.
[[nodiscard]] nlohmann::json faulty_json(const Model& model, const PartSet& faulty);
[[nodiscard]] nlohmann::json to_json(const Model& model, const RepairPlan& plan);
[[nodiscard]] nlohmann::json to_json(const Model& model, const AssemblyPlan& plan);
[[nodiscard]] nlohmann::json to_json(const PlanCost& cost);  // with its schedule
[[nodiscard]] nlohmann::json to_json(const Schedule& schedule);

// One flat JSON object of string and exact integer fields, in the given order.
using JsonField = std::pair<std::string, std::string>;  // value already JSON text
[[nodiscard]] JsonField json_string(const std::string& key, const std::string& value);
[[nodiscard]] JsonField json_count(const std::string& key, const Count& value);
[[nodiscard]] std::string json_object(const std::vector<JsonField>& fields);

// The graph as it has been expanded: nodes with their parts, hyperarcs with their two halves.
void write_graph_json(std::ostream& out, const AndOrGraph& graph);

}  // namespace aoplan
