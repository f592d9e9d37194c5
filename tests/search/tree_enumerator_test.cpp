// The lazy enumeration of solution trees: as many trees as the closed form says, each valid and
// none twice, on graphs too large to compare against the brute-force reference.

#include <set>
#include <string>

#include <gtest/gtest.h>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"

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

}  // namespace
}  // namespace aoplan
