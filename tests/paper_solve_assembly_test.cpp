// The literal transcription of the paper's SOLVE-ASSEMBLY / SOLVE-TASK (bench/paper_solve_assembly.hpp),
// the baseline of bench/graph_bench, against the closed forms of DESIGN §8 and tree for tree
// against the engine's TreeEnumerator, so that the baseline itself is known to be right.

#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../bench/paper_solve_assembly.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "support/closed_forms.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

using testing::catalan;
using testing::double_factorial;

using testing::Loaded;

std::string set_text(const PartSet& s) {
    std::string out = "{";
    s.for_each([&](PartIndex i) { out += std::to_string(i) + ","; });
    return out + "}";
}

// A tree as text: the first half of each task, in preorder.
std::string text_of(const paper::Tree& t) {
    if (t.trivial) return ".";
    std::string out = "(";  // appended, not "(" + ...: GCC 12 warns falsely (-Wrestrict) about that
    out += set_text(t.task.first);
    for (const paper::TreePtr& s : t.subtrees) out += text_of(*s);
    return out + ")";
}
std::string text_of(const AndOrGraph& g, const SolutionTree& t, int v = 0) {
    const SolutionTree::Vertex& x = t.vertices[static_cast<std::size_t>(v)];
    if (x.arc == SolutionTree::tip) return ".";
    std::string out = "(";
    out += set_text(g.parts(g.hyperarc(x.arc).first));
    out += text_of(g, t, x.first);
    out += text_of(g, t, x.second);
    return out + ")";
}

paper::TreeList paper_trees(const Loaded& p, Mode mode = Mode::assembly) {
    SinglePartGoals goals;
    paper::SolveAssembly solve(p.feasibility, goals);
    return solve.solve_assembly(PartSet::first(p.feasibility.part_count()), mode);
}


// Every tree is a full plan of the product: n - 1 tasks, rooted at the whole product.
void expect_full_plans(const paper::TreeList& trees, std::size_t n) {
    for (const paper::TreePtr& t : trees) {
        EXPECT_EQ(t->node, PartSet::first(n));
        EXPECT_EQ(paper::task_count(*t), n - 1);
    }
}

TEST(PaperSolveAssembly, CompleteProductHasDoubleFactorialTrees) {
    for (std::size_t n = 2; n <= 6; ++n) {
        SCOPED_TRACE(n);
        Loaded p(testing::complete_product(n));
        const paper::TreeList trees = paper_trees(p);
        EXPECT_EQ(Count(trees.size()), double_factorial(2 * static_cast<long>(n) - 3));
        expect_full_plans(trees, n);
    }
}

TEST(PaperSolveAssembly, ChainHasCatalanTrees) {
    for (std::size_t n = 2; n <= 9; ++n) {
        SCOPED_TRACE(n);
        Loaded p(testing::chain_product(n));
        const paper::TreeList trees = paper_trees(p);
        EXPECT_EQ(Count(trees.size()), catalan(n - 1));
        expect_full_plans(trees, n);
    }
}

TEST(PaperSolveAssembly, FourPartProductHasEightTrees) {
    Loaded p(testing::four_part_product());
    const paper::TreeList trees = paper_trees(p);
    EXPECT_EQ(trees.size(), 8U);
    expect_full_plans(trees, 4);
}

TEST(PaperSolveAssembly, SameTreesAsTheEngine) {
    for (const std::string& text : {testing::four_part_product(), testing::complete_product(5), testing::chain_product(7),
                                    testing::star_product(5)}) {
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            Loaded p(text);
            std::vector<std::string> paper_texts;
            for (const paper::TreePtr& t : paper_trees(p, mode)) paper_texts.push_back(text_of(*t));
            AndOrGraph graph(p.feasibility, mode);
            SinglePartGoals goals;
            SearchSpace space(graph, goals);
            std::vector<std::string> engine_texts;
            TreeEnumerator trees(space, graph.root());
            while (auto t = trees.next()) engine_texts.push_back(text_of(graph, *t));
            std::sort(paper_texts.begin(), paper_texts.end());
            std::sort(engine_texts.begin(), engine_texts.end());
            EXPECT_EQ(paper_texts, engine_texts);
            EXPECT_FALSE(paper_texts.empty());
        }
    }
}

TEST(PaperSolveAssembly, InfeasibleTasksAreSkippedAndUnsolvableNodesGiveNoTree) {
    // Two parts, p1 blocked by p0 in every direction: no task, so no tree.
    Loaded p(testing::contact_product(
        2, {{0, 1}},
        R"(, "blocking": [{"part": "p1", "by": "p0", "directions": ["+x", "-x", "+y", "-y", "+z", "-z"]}])"));
    EXPECT_TRUE(paper_trees(p, Mode::disassembly).empty());
}

TEST(PaperSolveAssembly, MultiplyIsTheCartesianProduct) {
    auto leaf = [](PartIndex i) {
        auto t = std::make_shared<paper::Tree>();
        t->node = PartSet::single(i);
        return paper::TreePtr(t);
    };
    const std::list<paper::TreeList> lists{{leaf(0), leaf(1)}, {leaf(2), leaf(3), leaf(4)}};
    const std::list<paper::TreeList> product = paper::multiply(lists);
    ASSERT_EQ(product.size(), 6U);
    EXPECT_EQ(product.front().front()->node, PartSet::single(0));
    EXPECT_EQ(product.front().back()->node, PartSet::single(2));
    EXPECT_EQ(product.back().front()->node, PartSet::single(1));
    EXPECT_EQ(product.back().back()->node, PartSet::single(4));
    EXPECT_EQ(paper::multiply({}).size(), 1U);
    EXPECT_TRUE(paper::multiply({{leaf(0)}, {}}).empty());
}

}  // namespace
}  // namespace aoplan
