// Best plans under each criterion of DESIGN §9 on products worked out by hand: TreeRanker and
// the changes search for full plans, RepairRanker for repairs.

#include <gtest/gtest.h>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/sequence_search.hpp"
#include "aoplan/search/tree_ranker.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

using testing::Loaded;

// The best full plan's cost and its first task's moving side, by TreeRanker or, for changes,
// the sequence search.
struct Best {
    double cost;
    std::string first_moving;
    std::size_t tasks;
};

Best best_full(const Loaded& p, Mode mode, Criterion c) {
    const CostModel costs(p.feasibility);
    if (c == Criterion::changes) {
        const auto r = best_assembly_sequences(p.feasibility, mode, costs, 1, Deadline());
        EXPECT_TRUE(r.proven_optimal);
        const auto& plan = r.plans.at(0);
        return {plan.cost.total, p.model.label(plan.plan.tasks.front().details.moving), plan.plan.tasks.size()};
    }
    AndOrGraph graph(p.feasibility, mode);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeRanker ranker(space, [&](const PartSet& a, const PartSet& b) { return costs.task_weight(a, b, mode, c); },
                      c == Criterion::makespan ? Combine::max : Combine::sum);
    const AssemblyPlan plan{mode, task_steps(ranker.tree(graph.root(), 0), graph)};
    const double ranked = *ranker.cost(graph.root(), 0);
    EXPECT_DOUBLE_EQ(evaluate(plan, c, costs).total, ranked);  // the plan costs what the ranker said
    return {ranked, p.model.label(plan.tasks.front().details.moving), plan.tasks.size()};
}

// A on B on C, each leaving upwards only, C listed first. Disassembly either lifts A (+z) then
// B (+z; of two equal sides the one without the lowest-listed part, C, moves), or drops C (-z,
// the smaller side) from AB then lifts A (+z; B is listed before A). Lifting A off BC is slow (an annotation adds 3 s),
// so `time` prefers dropping C first (1 + 1 = 2 s against 1 + 3 + 1 = 5 s); but that changes
// direction once (10 s), so `changes` prefers the straight lift: 5 + 0 against 2 + 10.
const char* const stack = R"({
  "parts": [{"id": "C"}, {"id": "B"}, {"id": "A"}],
  "contacts": [{"parts": ["A", "B"], "free": ["+z"]}, {"parts": ["B", "C"], "free": ["+z"]}],
  "tasks": [{"split": [["A"], ["B", "C"]], "time": {"disassembly": 3}}],
  "costs": {"direction_change": 10}
})";

TEST(BestPlans, TimeAndChangesDisagree) {
    const Loaded p(stack);
    const Best time = best_full(p, Mode::disassembly, Criterion::time);
    EXPECT_EQ(time.cost, 2.0);
    EXPECT_EQ(time.first_moving, "C");
    const Best changes = best_full(p, Mode::disassembly, Criterion::changes);
    EXPECT_EQ(changes.cost, 5.0);
    EXPECT_EQ(changes.first_moving, "A");
    EXPECT_EQ(best_full(p, Mode::disassembly, Criterion::tasks).cost, 2.0);
}

// Four parts all in contact, 1 s a task. Every tree has 3 tasks; the balanced ones (ab|cd,
// ac|bd, ad|bc at the root) cost 0.5 s more in assembly, so `time` takes a caterpillar (3 s),
// while `makespan` takes a balanced tree: two joins in parallel, then the last, 1 + 0.5 + 1
// = 2.5 s against 3 s.
TEST(BestPlans, MakespanPrefersABalancedTree) {
    std::string extra = R"(, "tasks": [
        {"split": [["p0", "p1"], ["p2", "p3"]], "time": {"assembly": 0.5}},
        {"split": [["p0", "p2"], ["p1", "p3"]], "time": {"assembly": 0.5}},
        {"split": [["p0", "p3"], ["p1", "p2"]], "time": {"assembly": 0.5}}])";
    const Loaded p(testing::contact_product(4, {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}, extra));
    const Best time = best_full(p, Mode::assembly, Criterion::time);
    EXPECT_EQ(time.cost, 3.0);
    const Best makespan = best_full(p, Mode::assembly, Criterion::makespan);
    EXPECT_EQ(makespan.cost, 2.5);
    EXPECT_EQ(makespan.tasks, 3u);
    // The caterpillar's makespan is its time, 3; the balanced tree's time is 3.5.
    const CostModel costs(p.feasibility);
    AndOrGraph graph(p.feasibility, Mode::assembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeRanker by_makespan(space, [&](const PartSet& a, const PartSet& b) { return costs.task_time(a, b, Mode::assembly); },
                           Combine::max);
    const AssemblyPlan balanced{Mode::assembly, task_steps(by_makespan.tree(graph.root(), 0), graph)};
    EXPECT_EQ(evaluate(balanced, Criterion::time, costs).total, 3.5);
    EXPECT_EQ(balanced.tasks.back().details.moving.size(), 2u);  // the last join puts two pairs together
}

TEST(BestPlans, TopKComeInOrderAndAreDistinct) {
    // Complete product of 5, unit times: every tree costs 4 under `time`; under `makespan` the
    // best is 3 (a pair and a triple built in parallel), and there are (2*5-3)!! = 105 trees.
    const Loaded p(testing::complete_product(5));
    const CostModel costs(p.feasibility);
    AndOrGraph graph(p.feasibility, Mode::assembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeRanker ranker(space, [&](const PartSet& a, const PartSet& b) { return costs.task_time(a, b, Mode::assembly); },
                      Combine::max);
    std::set<std::string> seen;
    double last = 0;
    std::size_t n = 0;
    std::size_t at_three = 0;
    for (; ranker.cost(graph.root(), n); ++n) {
        const double c = *ranker.cost(graph.root(), n);
        EXPECT_GE(c, last);
        last = c;
        at_three += c == 3.0 ? 1 : 0;
        std::string key;
        for (const auto& v : ranker.tree(graph.root(), n).vertices) key += std::to_string(v.arc) + ",";
        EXPECT_TRUE(seen.insert(key).second);
    }
    EXPECT_EQ(n, 105u);
    EXPECT_EQ(*ranker.cost(graph.root(), 0), 3.0);
    EXPECT_EQ(last, 4.0);  // caterpillars
    // Makespan 3: split into a pair and a triple (10 ways), the triple built in 2 steps (3 ways)
    // in parallel with the pair's one; or 4 = caterpillars (5!/2 = 60) ... the rest.
    EXPECT_EQ(at_three, 105u - 60u);
}

TEST(BestPlans, SatelliteRepairUnderEachCriterion) {
    const Model model = load_model(testing::examples_dir() + "/satellite.json");
    const Feasibility f(model, model.resources);
    const CostModel costs(f);
    ReplacePart repair(f, repair_of(PartSet::single(*model.find_part("M")), false));
    // By hand (examples/satellite.json): take off P+A (10 + screws 20 = 30 s), lift out M
    // (10 + bolts 30 = 40 s), fit the spare (60 s), put M back (12 + 40 = 52 s), then P+A
    // (12 + 25 = 37 s): 4 tasks, 219 s. Taking B out too would add 2 tasks and 15 + 17 s.
    RepairRanker by_tasks(repair, costs, Criterion::tasks);
    EXPECT_EQ(by_tasks.next()->cost.total, 4.0);
    RepairRanker by_time(repair, costs, Criterion::time);
    const auto best = by_time.next();
    ASSERT_TRUE(best);
    EXPECT_EQ(best->cost.total, 219.0);
    EXPECT_EQ(best->plan.disassembly.size(), 2u);
    // The two plans through B: 30 + 15 + 40 + 60 + (52 + 17 | 17 + 52 with B first: 12 + 5 = 17,
    // then M into F+B 52) + 37 = 251 s each.
    const auto second = by_time.next();
    const auto third = by_time.next();
    ASSERT_TRUE(second && third);
    EXPECT_EQ(second->cost.total, 251.0);
    EXPECT_EQ(third->cost.total, 251.0);
    EXPECT_FALSE(by_time.next());
    // Changes: the best plan's tools go screwdriver, hex-4 | hex-4, screwdriver: two changes of
    // 15 s around... hex-4 twice in a row at the replacement; directions +z, +z, -z, -z: one
    // change of 5 s. 219 + 30 + 5 = 254 s.
    const auto changes = best_repair_sequences(repair, costs, 1, Deadline());
    ASSERT_EQ(changes.plans.size(), 1u);
    EXPECT_TRUE(changes.proven_optimal);
    EXPECT_EQ(changes.plans[0].cost.total, 254.0);
    EXPECT_EQ(changes.plans[0].cost.tool_changes, 2u);
    EXPECT_EQ(changes.plans[0].cost.direction_changes, 1u);
}

}  // namespace
}  // namespace aoplan
