#include "aoplan/repair/plan_ranking.hpp"

#include "aoplan/errors.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/goal_set.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/tree_ranker.hpp"

namespace aoplan {
namespace {

// A ranking that found no plan: no plan exists, unless the time limit stopped the search first
// (the changes search, which keeps its own deadline; other rankings stop in their graphs).
void stop_if_cut_short(bool empty, bool proven, double time_limit) {
    if (empty && !proven)
        throw LimitExceeded(LimitExceeded::Kind::time, "the time limit was reached before the search found a plan", 0, 0,
                            time_limit);
}

}  // namespace

FullPlanRanking rank_full_plans(const Feasibility& feasibility, Mode mode, Criterion criterion, std::size_t wanted,
                                const Deadline& deadline, double time_limit) {
    const CostModel costs(feasibility);
    FullPlanRanking out;
    if (criterion == Criterion::changes) {
        AssemblySequenceResult r = best_assembly_sequences(feasibility, mode, costs, wanted, deadline);
        out.proven_optimal = r.proven_optimal;
        out.plans = std::move(r.plans);
    } else {
        AndOrGraph graph(feasibility, mode);
        SinglePartGoals goals;
        SearchSpace space(graph, goals);
        TreeRanker ranker(space, [&](const PartSet& a, const PartSet& b) { return costs.task_weight(a, b, mode, criterion); },
                          criterion == Criterion::makespan ? Combine::max : Combine::sum);
        for (std::size_t k = 0; k < wanted && ranker.cost(graph.root(), k); ++k) {
            AssemblyPlan plan{mode, task_steps(ranker.tree(graph.root(), k), graph)};
            PlanCost cost = evaluate(plan, criterion, costs);
            out.plans.push_back({std::move(plan), std::move(cost)});
        }
    }
    stop_if_cut_short(out.plans.empty(), out.proven_optimal, time_limit);
    return out;
}

RepairPlanRanking rank_repair_plans(ReplacePart& repair, const CostModel& costs, Criterion criterion, std::size_t wanted,
                                    const Deadline& deadline, double time_limit, double look_ahead) {
    RepairPlanRanking out;
    if (criterion == Criterion::changes) {
        SequenceSearchResult r = best_repair_sequences(repair, costs, wanted, deadline);
        out.proven_optimal = r.proven_optimal;
        out.plans = std::move(r.plans);
    } else {
        RepairRanker ranker(repair, costs, criterion);
        while (out.plans.size() < wanted) {
            auto p = ranker.next();
            if (!p) break;
            out.plans.push_back(std::move(*p));
        }
        if (look_ahead > 0 && !out.plans.empty()) {
            try {
                ranker.take_in(out.plans.back().cost.total * (1 + look_ahead));
            } catch (const LimitExceeded&) {
                // The graph stays whole (a node stops unexpanded); the plans stand.
            }
        }
    }
    stop_if_cut_short(out.plans.empty(), out.proven_optimal, time_limit);
    return out;
}

std::string no_repair_plan_reason(const Model& model, const PartSet& faulty, ReplacePart& repair) {
    return "no plan replaces " + model.brief_label(faulty, ",") + ": " + repair.why_no_plan();
}

}  // namespace aoplan
