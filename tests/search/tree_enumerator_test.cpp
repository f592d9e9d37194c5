// The lazy enumeration of solution trees: as many trees as the closed form says, each valid and
// none twice, on graphs too large to compare against the brute-force reference; and the same
// trees in the same order as the cursor enumerator it replaced (cursor_tree_enumerator.hpp).

#include <cstdint>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "cursor_tree_enumerator.hpp"
#include "reference/random_model.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

std::string canonical(const SolutionTree& t, const AndOrGraph& g) {
    std::set<std::string> arcs;
    for (const auto& v : t.vertices)
        if (v.arc != SolutionTree::tip) {
            const Hyperarc& h = g.hyperarc(v.arc);
            arcs.insert(g.model().label(g.parts(h.parent), "") + ">" + g.model().label(g.parts(h.first), ""));
        }
    std::string out;
    for (const auto& a : arcs) out += a + ";";
    return out;
}

TEST(TreeEnumerator, CompleteEightPartProductHasThirteenDoubleFactorialTrees) {
    const testing::Loaded p(testing::complete_product(8));
    AndOrGraph graph(p.feasibility, Mode::assembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeEnumerator trees(space, graph.root());
    std::set<std::string> seen;
    while (auto t = trees.next()) {
        ASSERT_EQ(t->task_count(), 7u);  // a full tree of n parts has n-1 tasks
        ASSERT_EQ(t->tips().size(), 8u);
        for (NodeId tip : t->tips()) ASSERT_EQ(graph.parts(tip).size(), 1u);
        ASSERT_TRUE(seen.insert(canonical(*t, graph)).second);
    }
    EXPECT_EQ(seen.size(), 135135u);  // 13!! = 13*11*9*7*5*3
    EXPECT_FALSE(trees.next());       // stays finished
}

TEST(TreeEnumerator, TreeStructureIsPreorderWithValidOrders) {
    const testing::Loaded p(testing::chain_product(6));
    AndOrGraph graph(p.feasibility, Mode::assembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeEnumerator trees(space, graph.root());
    std::size_t n = 0;
    while (auto t = trees.next()) {
        ++n;
        for (std::size_t k = 0; k < t->vertices.size(); ++k) {
            const auto& v = t->vertices[k];
            if (v.arc == SolutionTree::tip) continue;
            ASSERT_GT(v.first, static_cast<int>(k));
            ASSERT_GT(v.second, v.first);
            const Hyperarc& h = graph.hyperarc(v.arc);
            EXPECT_EQ(h.parent, v.node);
            EXPECT_EQ(t->vertices[static_cast<std::size_t>(v.first)].node, h.first);
            EXPECT_EQ(t->vertices[static_cast<std::size_t>(v.second)].node, h.second);
        }
        const auto order = t->task_order(Mode::assembly);
        EXPECT_EQ(order.back(), 0u);  // the product is made last
        EXPECT_EQ(t->task_order(Mode::disassembly).front(), 0u);
    }
    EXPECT_EQ(n, 42u);  // Catalan(5)
}

// next(SolutionTree&) reuses the caller's tree and the enumerator's cursors; a moved enumerator
// goes on where it was, and the one moved from starts again. Against next() of a fresh one.
TEST(TreeEnumerator, ReusedTreeAndMovedEnumeratorGiveTheSameSequence) {
    const testing::Loaded p(testing::complete_product(6));
    AndOrGraph graph(p.feasibility, Mode::assembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    std::vector<std::string> expected;
    {
        TreeEnumerator fresh(space, graph.root());
        while (auto t = fresh.next()) expected.push_back(canonical(*t, graph));
    }
    ASSERT_EQ(expected.size(), 945u);  // 9!!
    TreeEnumerator first(space, graph.root());
    SolutionTree tree;
    std::vector<std::string> seen;
    for (int k = 0; k < 100 && first.next(tree); ++k) seen.push_back(canonical(tree, graph));
    TreeEnumerator moved(std::move(first));
    while (moved.next(tree)) seen.push_back(canonical(tree, graph));
    EXPECT_EQ(seen, expected);
    EXPECT_FALSE(moved.next(tree));
    ASSERT_TRUE(first.next(tree));  // NOLINT(bugprone-use-after-move): moved from, it starts again
    EXPECT_EQ(canonical(tree, graph), expected.front());
}

TEST(TreeEnumerator, NoTreeWhenTheRootIsUnsolvable) {
    // p0 and p1 glued permanently: no disassembly task.
    const testing::Loaded p(R"({"parts": [{"id": "a"}, {"id": "b"}],
        "attachments": [{"id": "weld", "parts": ["a", "b"], "permanent": true}]})");
    AndOrGraph graph(p.feasibility, Mode::disassembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeEnumerator trees(space, graph.root());
    EXPECT_FALSE(trees.next());
    AndOrGraph assembly(p.feasibility, Mode::assembly);  // assembly may make a permanent joint
    SearchSpace assembly_space(assembly, goals);
    TreeEnumerator assembly_trees(assembly_space, assembly.root());
    EXPECT_TRUE(assembly_trees.next());
}

// Up to `limit` trees of `root`, from the odometer (its own tree, through advance(), and a copy
// through next(SolutionTree&)) against the cursor enumerator: vertex for vertex, the same
// sequence, ending together. Returns how many trees were compared.
std::size_t compare_with_cursors(SearchSpace& space, NodeId root, std::size_t limit) {
    TreeEnumerator odometer(space, root);
    TreeEnumerator copying(space, root);
    testing::CursorTreeEnumerator cursors(space, root);
    SolutionTree copy;
    std::size_t n = 0;
    for (;; ++n) {
        const auto expected = cursors.next();
        const bool more = odometer.advance();
        EXPECT_EQ(copying.next(copy), more);
        EXPECT_EQ(more, expected.has_value()) << "after " << n << " trees";
        if (!more || !expected || n == limit) break;
        const auto& got = odometer.tree().vertices;
        const auto& want = expected->vertices;
        EXPECT_EQ(copy.vertices.size(), got.size());
        EXPECT_EQ(got.size(), want.size()) << "tree " << n;
        for (std::size_t k = 0; k < got.size() && k < want.size() && k < copy.vertices.size(); ++k) {
            EXPECT_EQ(got[k].node, want[k].node) << "tree " << n << " vertex " << k;
            EXPECT_EQ(got[k].arc, want[k].arc) << "tree " << n << " vertex " << k;
            EXPECT_EQ(got[k].first, want[k].first) << "tree " << n << " vertex " << k;
            EXPECT_EQ(got[k].second, want[k].second) << "tree " << n << " vertex " << k;
            EXPECT_EQ(copy.vertices[k].arc, want[k].arc) << "tree " << n << " vertex " << k;
            EXPECT_EQ(copy.vertices[k].second, want[k].second) << "tree " << n << " vertex " << k;
        }
        if (::testing::Test::HasFailure()) break;
    }
    return n;
}

TEST(TreeEnumerator, SameTreesAsTheCursorEnumeratorOnCompleteChainAndStarProducts) {
    const std::pair<std::string, std::size_t> products[] = {
        {testing::complete_product(7), 10395},  // 11!!
        {testing::chain_product(8), 429},       // Catalan(7)
        {testing::star_product(6), 0},
        {testing::four_part_product(), 8},      // DESIGN §8
    };
    for (const auto& [text, trees] : products) {
        const testing::Loaded p(text);
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            AndOrGraph graph(p.feasibility, mode);
            SinglePartGoals goals;
            SearchSpace space(graph, goals);
            const std::size_t n = compare_with_cursors(space, graph.root(), 1'000'000);
            if (trees) {
                EXPECT_EQ(n, trees);
            }
        }
    }
}

// Random products in both modes, and the disassembly spaces of their repairs (goals that are
// whole pieces; with modules, optional goals that a tree may stop at or go through).
TEST(TreeEnumerator, SameTreesAsTheCursorEnumeratorOnRandomProductsAndRepairs) {
    reference::RandomModelOptions options;
    options.max_parts = 9;
    std::size_t trees = 0, repair_trees = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(200); ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const testing::Loaded p(reference::random_model_json(seed, options));
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            AndOrGraph graph(p.feasibility, mode);
            SinglePartGoals goals;
            SearchSpace space(graph, goals);
            trees += compare_with_cursors(space, graph.root(), 3000);
        }
        for (PartIndex faulty = 0; faulty < p.model.part_count(); ++faulty)
            for (bool modules : {false, true}) {
                ReplacePart repair(p.feasibility, repair_of(PartSet::single(faulty), modules));
                for (NodeId root : repair.disassembly_roots())
                    repair_trees += compare_with_cursors(repair.disassembly_space(), root, 3000);
            }
        if (HasFailure()) break;
    }
    EXPECT_GT(trees, 10000u);
    EXPECT_GT(repair_trees, 1000u);
}

}  // namespace
}  // namespace aoplan
