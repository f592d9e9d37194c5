#pragma once
// The JSON document of each command (what `aoplan COMMAND --json` prints, and what the Python
// module returns): one builder per document, shared by every front end, so that they cannot
// drift apart. Each starts with the version that wrote it and the $id of its schema (schemas/;
// docs/SCHEMAS.md). Documents holding counts are JSON text, since counts pass 2^64 quickly.
//
// Plan lists are written piece by piece (a list may hold millions of plans): the head, the
// plans separated by commas (each as to_json(...).dump() or a JsonlWriter line without its
// '\n'), then plan_list_tail.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/feasibility/model_check.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/repair/plan_ranking.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/graph_counter.hpp"

namespace aoplan {

// "aoplan_version" and "schema", the first two fields of every document.
[[nodiscard]] std::vector<JsonField> document_envelope(const char* schema);

// count: the full graph's sizes and its plans.
[[nodiscard]] std::string count_document(Mode mode, const GraphCounts& counts);
// replace/replan --count.
[[nodiscard]] std::string repair_count_document(const Model& model, const PartSet& faulty, const RepairCounts& counts);
// check: what the text summary says, in full. `file` names the model as messages do.
[[nodiscard]] nlohmann::json check_document(const std::string& file, const Model& model,
                                            const std::vector<Warning>& warnings);

// --best (`best`) or --top K: the plans, cheapest first; `faulty` empty for full plans. With no
// plan the document is what a front end that must answer gives (the command line prints none):
// "plan": null or "plans": [].
[[nodiscard]] nlohmann::json ranking_document(const Model& model, Criterion criterion, bool best,
                                              const FullPlanRanking& ranking);
[[nodiscard]] nlohmann::json ranking_document(const Model& model, const PartSet& faulty, Criterion criterion, bool best,
                                              const RepairPlanRanking& ranking);

// plan --json and replace/replan --json: the text up to the first plan.
[[nodiscard]] std::string plan_list_head(Mode mode);
[[nodiscard]] std::string repair_plan_list_head(const Model& model, const PartSet& faulty);
inline constexpr const char* plan_list_tail = "]}";

// Why no full plan exists, for a product whose graph has no solution: the dead ends found from
// the root ("no feasible assembly plan for NAME:\n...").
[[nodiscard]] std::string no_full_plan_reason(const Feasibility& feasibility, Mode mode);
// The same from what a counting pass without a tree found (GraphCounts::dead_ends): no graph is
// built again.
[[nodiscard]] std::string no_full_plan_reason(const Feasibility& feasibility, Mode mode, const GraphCounts& counts);


// The model's name, or "the product": how messages name it.
[[nodiscard]] std::string title_of(const Model& model);

}  // namespace aoplan
