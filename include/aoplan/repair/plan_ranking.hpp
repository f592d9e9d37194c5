#pragma once
// The K cheapest plans under a criterion (DESIGN §9), whichever search the criterion needs:
// the tree ranker for tasks, time and makespan, whose costs add up (or take the maximum) over a
// tree, and the sequence search for changes, whose cost depends on the order. What
// `plan --best/--top` and `replace/replan --best/--top` compute, for every front end.

#include <cstddef>
#include <string>
#include <vector>

#include "aoplan/deadline.hpp"
#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/plans/plan.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/repair/sequence_search.hpp"

namespace aoplan {

struct FullPlanRanking {
    std::vector<RankedAssembly> plans;  // cheapest first, at most the number wanted
    // False when the deadline stopped the changes search: the plans are the best found.
    bool proven_optimal = true;
};

struct RepairPlanRanking {
    std::vector<RankedPlan> plans;
    bool proven_optimal = true;
};

// Full plans of the whole product. With no plan, proven_optimal says that none exists; a
// changes search that its deadline stopped before the first plan throws LimitExceeded (time),
// naming `time_limit` seconds.
[[nodiscard]] FullPlanRanking rank_full_plans(const Feasibility& feasibility, Mode mode, Criterion criterion,
                                              std::size_t wanted, const Deadline& deadline, double time_limit);

// Repair plans of `repair`'s request, the same way. With `look_ahead` > 0 and a tree criterion,
// once the plans are found, the disassembly nodes that a plan costing up to (1 + look_ahead)
// times the last one could pass through are expanded too (RepairRanker::take_in), for a repair
// in progress whose later replans search the same graph (RepairSession); a limit reached
// meanwhile stops that, not the ranking.
[[nodiscard]] RepairPlanRanking rank_repair_plans(ReplacePart& repair, const CostModel& costs, Criterion criterion,
                                                  std::size_t wanted, const Deadline& deadline, double time_limit,
                                                  double look_ahead = 0);

// Why no plan replaces the faulty parts of `repair` ("no plan replaces M: ..."), as the command
// line, the Python module and the service all say it.
[[nodiscard]] std::string no_repair_plan_reason(const Model& model, const PartSet& faulty, ReplacePart& repair);

}  // namespace aoplan
