// The best-first TreeRanker against the ranker over the whole graph, and what the best-first
// search leaves unexpanded in repairs whose best plans are worked out by hand.
//
// Both rankers give trees in order of cost; among trees of equal cost the order follows the
// hyperarc numbering of each one's own graph, which the order of expansion decides. So the
// first K trees, and then every tree that ties with the K-th, are compared as sets of
// (cost, tasks): exactly the same trees with exactly the same costs.

#include <algorithm>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/tree_ranker.hpp"
#include "reference/random_model.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace aoplan {

// Sets as their part numbers in failure messages.
void PrintTo(const PartSet& s, std::ostream* os) {
    *os << "{";
    for (PartIndex i : s.indices()) *os << " p" << i;
    *os << " }";
}

namespace {

using testing::Loaded;

using Task = std::pair<PartSet, PartSet>;  // the node split, the half holding its lowest part
using Tasks = std::vector<Task>;

Tasks tasks_of(const SolutionTree& t, const AndOrGraph& g) {
    Tasks out;
    for (const SolutionTree::Vertex& v : t.vertices)
        if (v.arc != SolutionTree::tip) out.emplace_back(g.parts(v.node), g.parts(g.hyperarc(v.arc).first));
    std::sort(out.begin(), out.end());
    return out;
}

struct FirstTrees {
    std::vector<double> costs;                // of the first k, in order
    std::vector<std::pair<double, Tasks>> trees;  // the first k and their ties, sorted
    bool all_ties = true;                     // false: more than `cap` ties, not listed
    bool operator==(const FirstTrees&) const = default;
};

// The first k trees of `root`, then every one that costs as much as the k-th (up to `cap`);
// the costs must come out in order.
FirstTrees first_trees(TreeRanker& ranker, NodeId root, const AndOrGraph& g, std::size_t k, std::size_t cap = 400) {
    FirstTrees out;
    for (std::size_t i = 0;; ++i) {
        const auto c = ranker.cost(root, i);
        if (!c) break;
        if (!out.costs.empty()) {
            EXPECT_GE(*c, out.costs.back()) << "rank " << i;
        }
        if (i >= k && *c > out.costs.back()) break;
        if (i >= cap) {
            out.all_ties = false;
            out.trees.clear();
            break;
        }
        if (i < k) out.costs.push_back(*c);
        out.trees.emplace_back(*c, tasks_of(ranker.tree(root, i), g));
    }
    std::sort(out.trees.begin(), out.trees.end());
    return out;
}

std::size_t expanded_nodes(const AndOrGraph& g) {
    std::size_t n = 0;
    for (NodeId k = 0; k < g.node_count(); ++k) n += g.expanded(k) ? 1 : 0;
    return n;
}

constexpr std::size_t kTop = 12;

TEST(TreeRanker, BestFirstRanksTheTreesOfTheWholeGraph) {
    reference::RandomModelOptions options;
    options.min_parts = 6;
    options.max_parts = 10;
    options.costs = true;
    std::size_t compared = 0, pruned = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(60); ++seed) {
        const Loaded l(reference::random_model_json(seed, options));
        const CostModel costs(l.feasibility);
        for (PartIndex part = 0; part < l.model.part_count(); ++part)
            for (Criterion criterion : {Criterion::tasks, Criterion::time})
                for (Combine combine : {Combine::sum, Combine::max}) {
                    SCOPED_TRACE(::testing::Message() << "seed " << seed << " part p" << part << " " << to_string(criterion)
                                                    << (combine == Combine::sum ? " sum" : " max"));
                    auto weight = [&](const PartSet& a, const PartSet& b) {
                        return costs.task_weight(a, b, Mode::disassembly, criterion);
                    };
                    // Every task weighs at least the task cost of the mode (attachment times are
                    // never negative); half the cases bound by zero instead.
                    const double least = (seed + part) % 2 == 0 ? costs.least_task_weight(Mode::disassembly, criterion) : 0.0;

                    ReplacePart whole(l.feasibility, repair_of(PartSet::single(part)));
                    ReplacePart best_first(l.feasibility, repair_of(PartSet::single(part)));
                    ASSERT_EQ(whole.disassembly_roots().size(), best_first.disassembly_roots().size());
                    if (whole.disassembly_roots().empty()) continue;
                    TreeRanker all(whole.disassembly_space(), weight, combine);
                    TreeRanker lazy(best_first.disassembly_space(), weight, combine, best_first.disassembly_roots(),
                                    [&](NodeId, const PartSet&) { return least; });
                    const NodeId root = whole.disassembly_roots()[0];
                    ASSERT_EQ(whole.disassembly_graph().parts(root),
                              best_first.disassembly_graph().parts(best_first.disassembly_roots()[0]));
                    const auto want = first_trees(all, root, whole.disassembly_graph(), kTop);
                    const auto got = first_trees(lazy, best_first.disassembly_roots()[0], best_first.disassembly_graph(), kTop);
                    EXPECT_EQ(got.costs, want.costs);
                    if (got.all_ties && want.all_ties) {
                        EXPECT_EQ(got.trees, want.trees);
                        ++compared;
                    }
                    if (expanded_nodes(best_first.disassembly_graph()) < expanded_nodes(whole.disassembly_graph())) ++pruned;
                }
    }
    EXPECT_GT(compared, 8 * testing::scaled(60));  // about 32 a product in the release build
    EXPECT_GT(pruned, compared / 10);  // the comparison covers searches that left nodes out
}

// take_in(budget) after a first ranking: every task node of every tree of the whole graph that
// costs no more than the budget is expanded (what a later search up to that cost will look at
// is there), and the ranking goes on as before, the same trees as the whole graph's; and so does
// a ranker made afterwards on the graph expanded, with the bounds and weights that gives it.
TEST(TreeRanker, TakeInExpandsTheNodesOfEveryTreeWithinItsBudget) {
    reference::RandomModelOptions options;
    options.min_parts = 6;
    options.max_parts = 10;
    options.costs = true;
    std::size_t checked = 0, grown = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(40); ++seed) {
        const Loaded l(reference::random_model_json(seed, options));
        const CostModel costs(l.feasibility);
        for (PartIndex part = 0; part < l.model.part_count(); ++part)
            for (Combine combine : {Combine::sum, Combine::max}) {
                SCOPED_TRACE(::testing::Message() << "seed " << seed << " part p" << part << (combine == Combine::sum ? " sum" : " max"));
                auto weight = [&](const PartSet& a, const PartSet& b) { return costs.task_weight(a, b, Mode::disassembly, Criterion::time); };
                ReplacePart whole(l.feasibility, repair_of(PartSet::single(part)));
                ReplacePart best_first(l.feasibility, repair_of(PartSet::single(part)));
                if (whole.disassembly_roots().empty()) continue;
                const NodeId root = whole.disassembly_roots()[0];
                const NodeId lazy_root = best_first.disassembly_roots()[0];
                TreeRanker all(whole.disassembly_space(), weight, combine);
                TreeRanker lazy(best_first.disassembly_space(), weight, combine, best_first.disassembly_roots(),
                                [&](NodeId, const PartSet&) { return costs.least_task_weight(Mode::disassembly, Criterion::time); });
                const auto best = lazy.cost(lazy_root, 0);
                if (!best) continue;
                const std::size_t before = expanded_nodes(best_first.disassembly_graph());
                const double budget = *best * (1 + 0.1 * static_cast<double>(seed % 5));
                lazy.take_in(budget);
                if (expanded_nodes(best_first.disassembly_graph()) > before) ++grown;
                const AndOrGraph& g = whole.disassembly_graph();
                const AndOrGraph& h = best_first.disassembly_graph();
                for (std::size_t k = 0; k < 2000; ++k) {
                    const auto c = all.cost(root, k);
                    if (!c || *c > budget) break;
                    for (const SolutionTree::Vertex& v : all.tree(root, k).vertices) {
                        if (v.arc == SolutionTree::tip) continue;
                        const auto n = h.find(g.parts(v.node));
                        ASSERT_TRUE(n && h.expanded(*n)) << "tree " << k << " of cost " << *c << " within " << budget;
                    }
                    ++checked;
                }
                const auto want = first_trees(all, root, g, kTop);
                const auto got = first_trees(lazy, lazy_root, h, kTop);
                EXPECT_EQ(got.costs, want.costs);
                if (got.all_ties && want.all_ties) {
                    EXPECT_EQ(got.trees, want.trees);
                }
                // A second ranker on the graph the first expanded, as a repair's next replan:
                // its bounds below the expanded nodes come from their hyperarcs, its weights
                // from those the first ranker kept; the same trees again.
                std::vector<double> kept_weights;
                {
                    TreeRanker first(best_first.disassembly_space(), weight, combine, best_first.disassembly_roots(),
                                     [&](NodeId, const PartSet&) { return 0.0; }, &kept_weights);
                    (void)first.cost(lazy_root, 0);
                }
                TreeRanker again(best_first.disassembly_space(), weight, combine, best_first.disassembly_roots(),
                                 [&](NodeId, const PartSet&) { return 0.0; }, &kept_weights);
                const auto got_again = first_trees(again, lazy_root, h, kTop);
                EXPECT_EQ(got_again.costs, want.costs);
                if (got_again.all_ties && want.all_ties) {
                    EXPECT_EQ(got_again.trees, want.trees);
                }
            }
    }
    EXPECT_GT(checked, 20 * testing::scaled(40));
    EXPECT_GT(grown, testing::scaled(40) / 2);  // budgets that reached nodes the first ranking had not (34 in the release build)
}

TEST(TreeRanker, BestFirstWithZeroWeightsRanksEveryTree) {
    // All weights zero: every tree ties at cost 0, the budget stays at 0, and every node must
    // still be taken in, all of them at the same bound. Chain of 7 parts, repair of p3 (its
    // trees take the two ends off in pieces, in either order).
    const Loaded l(testing::chain_product(7));
    auto zero = [](const PartSet&, const PartSet&) { return 0.0; };
    ReplacePart whole(l.feasibility, repair_of(PartSet::single(3)));
    ReplacePart best_first(l.feasibility, repair_of(PartSet::single(3)));
    TreeRanker all(whole.disassembly_space(), zero, Combine::sum);
    TreeRanker lazy(best_first.disassembly_space(), zero, Combine::sum, best_first.disassembly_roots(),
                    [](NodeId, const PartSet&) { return 0.0; });
    const auto want = first_trees(all, whole.disassembly_roots()[0], whole.disassembly_graph(), 1000);
    const auto got = first_trees(lazy, best_first.disassembly_roots()[0], best_first.disassembly_graph(), 1000);
    ASSERT_TRUE(want.all_ties);
    EXPECT_EQ(got, want);
    EXPECT_GT(want.trees.size(), 1u);
}

TEST(TreeRanker, BestFirstRanksOnlyItsRoots) {
    const Loaded l(testing::chain_product(5));
    ReplacePart repair(l.feasibility, repair_of(PartSet::single(2)));
    TreeRanker lazy(repair.disassembly_space(), [](const PartSet&, const PartSet&) { return 1.0; }, Combine::sum,
                    repair.disassembly_roots(), [](NodeId, const PartSet&) { return 1.0; });
    ASSERT_EQ(lazy.cost(repair.disassembly_roots()[0], 0), 2.0);  // remove p0-p1, then p3-p4 (or the other way)
    const NodeId other = repair.disassembly_roots()[0] + 1;
    ASSERT_LT(other, repair.disassembly_graph().node_count());
    EXPECT_THROW((void)lazy.cost(other, 0), std::invalid_argument);
}

// Several faulty parts make the lower bound below a node inconsistent (a task may leave faulty
// parts on both sides, and the bound of one side alone can drop by more than the task costs), and
// the search then takes nodes in again when their path improves. Against every plan listed by
// ReplacePart and costed one by one, on random products of 6 to 8 parts, more than the brute-force
// reference takes (up to 10,000 plans): the first 8 costs.
TEST(RepairRankerBestFirst, SeveralFaultyPartsAgainstEveryPlan) {
    reference::RandomModelOptions options;
    options.min_parts = 6;
    options.max_parts = 8;
    options.costs = true;
    options.permanent_probability = 0.05;  // most faulty parts can be freed
    options.resources_probability = 0.1;
    std::size_t compared = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(120); ++seed) {
        const Loaded l(reference::random_model_json(seed, options));
        const CostModel costs(l.feasibility);
        const std::size_t n = l.model.part_count();
        for (PartIndex second : {n / 2, n - 1})
        for (Criterion criterion : {Criterion::tasks, Criterion::time}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " p0 p" << second << " " << to_string(criterion));
            const PartSet faulty = PartSet::single(0) | PartSet::single(second);
            ReplacePart counting(l.feasibility, repair_of(faulty));
            if (counting.count().plans > 10000) continue;
            std::vector<double> want;
            ReplacePart listing(l.feasibility, repair_of(faulty));
            while (auto plan = listing.next_plan()) want.push_back(evaluate(*plan, criterion, costs).total);
            std::sort(want.begin(), want.end());
            if (want.size() > 8) want.resize(8);
            ReplacePart ranked(l.feasibility, repair_of(faulty));
            RepairRanker ranker(ranked, costs, criterion);
            std::vector<double> got;
            while (got.size() < 8) {
                const auto p = ranker.next();
                if (!p) break;
                got.push_back(p->cost.total);
            }
            EXPECT_EQ(got, want);
            compared += want.empty() ? 0 : 1;
        }
    }
    EXPECT_GT(compared, testing::scaled(120) / 4);
}

// The best repair plan of `part` under the tasks criterion: its cost, its disassembly tasks,
// and how many disassembly nodes the search expanded to find it.
void expect_best_repair(const std::string& text, PartIndex part, double cost, std::size_t disassembly_tasks,
                        std::size_t expanded) {
    const Loaded l(text);
    const CostModel costs(l.feasibility);
    ReplacePart repair(l.feasibility, repair_of(PartSet::single(part)));
    RepairRanker ranker(repair, costs, Criterion::tasks);
    const auto best = ranker.next();
    ASSERT_TRUE(best);
    EXPECT_EQ(best->cost.total, cost);
    EXPECT_EQ(best->plan.disassembly.size(), disassembly_tasks);
    EXPECT_EQ(expanded_nodes(repair.disassembly_graph()), expanded);
}

// The best repair of an end of a product in which everything touches everything: lift the
// rest off it in one task and put it back in one (tasks criterion: 2). Nothing below the
// product needs looking at: one node expanded, where the whole disassembly graph has the
// 2^7 subassemblies holding p0.
TEST(RepairRankerBestFirst, CompleteProductExpandsOnlyTheProduct) { expect_best_repair(testing::complete_product(8), 0, 2, 1, 1); }

// A chain of 30, repair of p15 in the middle: both sides must come off (each piece removed is
// connected and holds no p15, so one side per task at best), then go back: 2 + 2 tasks. The
// search looks at the product and at the two nodes one task away that still need only one
// more task, p0-p15 and p15-p29; every other node holding p15 needs two more tasks after the
// first and is left unexpanded.
TEST(RepairRankerBestFirst, ChainExpandsOnlyTheNodesOfTheBestPlans) { expect_best_repair(testing::chain_product(30), 15, 4, 2, 3); }

}  // namespace
}  // namespace aoplan
