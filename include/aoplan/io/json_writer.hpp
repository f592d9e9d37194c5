#pragma once
// Plans, counts and graphs as JSON for machines. Counts are written as JSON integers of any
// size (they pass 2^64 quickly), so they are formatted here rather than through a JSON library.
// Every document is compact (no spaces), as nlohmann::json::dump() writes it, and names its
// schema (schemas/ in the repository; docs/DECISIONS.md, "JSON outputs and schemas").

#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/model/model.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/plans/plan.hpp"
#include "aoplan/search/tree_counter.hpp"

namespace aoplan {

// The $id of each output's schema, which the output carries as "schema". The number is the
// schema's version: it changes when a document stops validating against the previous one.
namespace schema_id {
inline constexpr const char* count = "urn:aoplan:count:1";
inline constexpr const char* repair_count = "urn:aoplan:repair-count:1";
inline constexpr const char* plans = "urn:aoplan:plans:1";
inline constexpr const char* repair_plans = "urn:aoplan:repair-plans:1";
inline constexpr const char* best = "urn:aoplan:best:1";
inline constexpr const char* top = "urn:aoplan:top:1";
inline constexpr const char* graph = "urn:aoplan:graph:1";
inline constexpr const char* check = "urn:aoplan:check:1";
inline constexpr const char* repair = "urn:aoplan:repair:1";  // aoplan serve (io/session_json.hpp)
}  // namespace schema_id

// Tools and quantities: {"tools": [...], QUANTITY: number, ...}, as the model writes them.
[[nodiscard]] nlohmann::json to_json(const Requirement& requirement);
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
[[nodiscard]] JsonField json_value(const std::string& key, const nlohmann::json& value);
[[nodiscard]] std::string json_object(const std::vector<JsonField>& fields);
// The fields without the braces (`"a":1,"b":2`), for documents written piece by piece.
[[nodiscard]] std::string json_fields(const std::vector<JsonField>& fields);

// The graph as it has been expanded, written piece by piece (a large graph is hundreds of MB):
// `head` first (the version and schema), the model's name and the mode, nodes with their parts,
// hyperarcs with their two halves and their task: the side that moves, the feasible directions
// (names and vectors), what it releases or fastens, its requirement and its time under `costs`.
void write_graph_json(std::ostream& out, const AndOrGraph& graph, const CostModel& costs,
                      const std::vector<JsonField>& head);

}  // namespace aoplan
