// Counts of the full AND/OR graph against the closed formulas of DESIGN §8; counts that pass
// 128 bits on the way (TreeCounter counts in 128-bit integers and again in GMP when one does not
// fit) against closed forms and an independent recurrence; repair disassembly counts against
// enumerated trees.

#include <algorithm>
#include <functional>
#include <map>
#include <tuple>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "reference/random_model.hpp"
#include "support/closed_forms.hpp"
#include "support/loaded.hpp"
#include "support/materialised.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

using testing::catalan;
using testing::double_factorial;
using testing::factorial;
using testing::power;

using testing::Loaded;

using FullCounts = testing::MaterialisedCounts;

FullCounts full_counts(const std::string& text, Mode mode = Mode::assembly) {
    const Loaded p(text);
    return testing::materialised_counts(p.feasibility, mode);
}


TEST(TreeCounter, CompleteProductMatchesClosedForms) {
    for (unsigned long n = 1; n <= 12; ++n) {
        SCOPED_TRACE(n);
        const FullCounts c = full_counts(testing::complete_product(n));
        EXPECT_EQ(Count(c.nodes), power(2, n) - 1);
        EXPECT_EQ(Count(c.hyperarcs), (power(3, n) - power(2, n + 1) + 1) / 2);
        EXPECT_EQ(c.trees, double_factorial(2 * static_cast<long>(n) - 3));
        EXPECT_EQ(c.sequences, factorial(n) * factorial(n - 1) / power(2, n - 1));
    }
}

TEST(TreeCounter, ChainMatchesClosedForms) {
    for (unsigned long n = 1; n <= 30; ++n) {
        SCOPED_TRACE(n);
        const FullCounts c = full_counts(testing::chain_product(n));
        EXPECT_EQ(c.nodes, n * (n + 1) / 2);
        EXPECT_EQ(c.hyperarcs, (n * n * n - n) / 6);
        EXPECT_EQ(c.trees, catalan(n - 1));
        EXPECT_EQ(c.sequences, factorial(n - 1));
    }
}

TEST(TreeCounter, CountsPassTwoToTheSixtyFourExactly) {
    const FullCounts c = full_counts(testing::chain_product(30));
    EXPECT_GT(c.sequences, power(2, 64));
    EXPECT_EQ(c.sequences.get_str(), "8841761993739701954543616000000");  // 29!
}

TEST(TreeCounter, HundredPartChainNeedsMoreThanOneWord) {
    const FullCounts c = full_counts(testing::chain_product(100), Mode::disassembly);
    EXPECT_EQ(c.nodes, 5050u);
    EXPECT_EQ(c.hyperarcs, 166650u);
    EXPECT_EQ(c.trees, catalan(99));
    EXPECT_EQ(c.sequences, factorial(99));
}

TEST(TreeCounter, StarMatchesClosedForms) {
    for (unsigned long n = 2; n <= 14; ++n) {
        SCOPED_TRACE(n);
        const FullCounts c = full_counts(testing::star_product(n));
        EXPECT_EQ(Count(c.nodes), power(2, n - 1) + n - 1);
        EXPECT_EQ(Count(c.hyperarcs), (n - 1) * power(2, n - 2));
        EXPECT_EQ(c.trees, factorial(n - 1));
        EXPECT_EQ(c.sequences, factorial(n - 1));
    }
}

TEST(TreeCounter, FourPartProductOfThePaper) {
    for (Mode mode : {Mode::assembly, Mode::disassembly}) {
        const FullCounts c = full_counts(testing::four_part_product(), mode);
        EXPECT_EQ(c.nodes, 12u);
        EXPECT_EQ(c.hyperarcs, 15u);
        EXPECT_EQ(c.trees, 8);
        EXPECT_EQ(c.sequences, 10);
    }
}

TEST(TreeCounter, DisconnectedProductHasNoPlanBeyondItsComponents) {
    // p0-p1 and p2-p3 with nothing between: the root splits only into the two components.
    const FullCounts c = full_counts(testing::contact_product(4, {{0, 1}, {2, 3}}));
    EXPECT_EQ(c.hyperarcs, 3u);  // root, p0p1, p2p3
    EXPECT_EQ(c.trees, 1);
    EXPECT_EQ(c.sequences, 2);   // the two inner tasks in either order after the first
}

const Count two_to_the_128 = power(2, 128);

// Chains around the 128-bit limit: sequences (n-1)! fit up to n = 35 (34! is 87% of 2^128) and
// pass it from n = 36, first in the root alone, then in more and more nodes below it.
TEST(TreeCounter, ChainsAroundTheWordLimit) {
    EXPECT_LT(factorial(34), two_to_the_128);
    EXPECT_GT(factorial(35), two_to_the_128);
    for (unsigned long n = 33; n <= 40; ++n) {
        SCOPED_TRACE(n);
        const FullCounts c = full_counts(testing::chain_product(n));
        EXPECT_EQ(c.trees, catalan(n - 1));
        EXPECT_EQ(c.sequences, factorial(n - 1));
    }
}

// The orders overflow 128 bits in every sub-chain of 36 parts or more while the trees still fit
// (Catalan(59) < 2^128): the count switches to GMP midway and keeps what it had.
TEST(TreeCounter, SixtyPartChainOverflowsMidway) {
    EXPECT_LT(catalan(59), two_to_the_128);
    const FullCounts c = full_counts(testing::chain_product(60));
    EXPECT_EQ(c.trees, catalan(59));
    EXPECT_EQ(c.sequences, factorial(59));
    EXPECT_GT(c.sequences, two_to_the_128);
}

// The node of parts first..first+parts-1 of a chain.
NodeId chain_node(AndOrGraph& graph, PartIndex first, PartIndex parts) {
    PartSet s;
    for (PartIndex i = first; i < first + parts; ++i) s.insert(i);
    return graph.node(s);
}

void expect_chain(const TreeCounts& c, unsigned long parts) {
    EXPECT_EQ(c.trees, catalan(parts - 1)) << parts << " parts";
    EXPECT_EQ(c.sequences, factorial(parts - 1)) << parts << " parts";
}

// One counter asked for several nodes, before and after the switch to GMP: the nodes counted in
// 128 bits keep their counts, also in copies.
TEST(TreeCounter, CountsSurviveTheSwitchToBigIntegers) {
    Loaded p(testing::chain_product(60));
    AndOrGraph graph(p.feasibility, Mode::assembly);
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    TreeCounter counter(space);
    expect_chain(counter.count(chain_node(graph, 40, 20)), 20);  // fits
    expect_chain(counter.count(graph.root()), 60);              // does not
    expect_chain(counter.count(chain_node(graph, 40, 20)), 20);
    expect_chain(counter.count(chain_node(graph, 0, 30)), 30);
    expect_chain(counter.count(chain_node(graph, 5, 50)), 50);
    expect_chain(counter.count(graph.root()), 60);
    // Copies and moves carry what was counted, in either kind of numbers.
    TreeCounter before_the_switch(space);
    expect_chain(before_the_switch.count(chain_node(graph, 10, 30)), 30);
    for (TreeCounter* original : {&before_the_switch, &counter}) {
        TreeCounter copy(*original);
        expect_chain(copy.count(chain_node(graph, 10, 30)), 30);
        expect_chain(copy.count(graph.root()), 60);
        TreeCounter moved(std::move(copy));
        expect_chain(moved.count(chain_node(graph, 3, 40)), 40);
    }
    expect_chain(before_the_switch.count(chain_node(graph, 10, 30)), 30);
}

// A limit stops the count, before or after the switch to GMP; the counter is left consistent and
// finishes once the limit is lifted.
TEST(TreeCounter, ResumesAfterALimit) {
    Loaded p(testing::chain_product(60));  // 1830 nodes; the sub-chains of 36 parts or more overflow 128 bits
    auto limit_nodes = [&](std::size_t nodes) {
        GraphSettings s;
        s.max_nodes = nodes;
        p.feasibility.set_graph_settings(s);
    };
    {
        limit_nodes(1500);
        AndOrGraph graph(p.feasibility, Mode::assembly);
        SinglePartGoals goals;
        SearchSpace space(graph, goals);
        TreeCounter counter(space);
        EXPECT_THROW((void)counter.count(graph.root()), LimitExceeded);
        EXPECT_THROW((void)counter.count(graph.root()), LimitExceeded);
        limit_nodes(0);
        expect_chain(counter.count(graph.root()), 60);
    }
    {
        limit_nodes(0);
        AndOrGraph graph(p.feasibility, Mode::assembly);
        SinglePartGoals goals;
        SearchSpace space(graph, goals);
        TreeCounter counter(space);
        expect_chain(counter.count(chain_node(graph, 24, 36)), 36);  // 35! does not fit: counting goes on in GMP
        ASSERT_LT(graph.node_count() + 100, 1830u);
        limit_nodes(graph.node_count() + 100);
        EXPECT_THROW((void)counter.count(graph.root()), LimitExceeded);
        limit_nodes(0);
        expect_chain(counter.count(graph.root()), 60);
        expect_chain(counter.count(chain_node(graph, 24, 36)), 36);
    }
}

// Chains whose goals are the single parts and some intervals (a custom goal set): their trees
// have many different task counts, which is where sequences need their counts by task count.
class IntervalGoals final : public GoalSet {
public:
    explicit IntervalGoals(std::function<bool(std::size_t, std::size_t)> goal) : goal_(std::move(goal)) {}
    [[nodiscard]] bool is_goal(const PartSet& s) const override {
        return s.size() == 1 || goal_(s.lowest(), s.lowest() + s.size() - 1);  // a chain's nodes are intervals
    }

private:
    std::function<bool(std::size_t, std::size_t)> goal_;
};

struct IntervalCounts {
    Count trees;
    std::map<std::size_t, Count> orders_by_tasks;
};
struct ChainReference {
    Count trees, sequences;
    Count largest;  // the largest count of any interval: of its trees, or of its orders with one task count
};

// The counts of a chain of n parts with those goals by the recurrence of DESIGN §7 written out over
// intervals (a split at k gives parts i..k-1 and k..j), with GMP and mpz_bin_uiui: no graph and
// nothing shared with TreeCounter.
ChainReference chain_reference(std::size_t n, const std::function<bool(std::size_t, std::size_t)>& goal) {
    std::vector<std::vector<IntervalCounts>> c(n, std::vector<IntervalCounts>(n));  // c[i][j]: parts i..j
    ChainReference r;
    for (std::size_t length = 1; length <= n; ++length)
        for (std::size_t i = 0; i + length <= n; ++i) {
            const std::size_t j = i + length - 1;
            IntervalCounts& x = c[i][j];
            if (length == 1 || goal(i, j)) {
                x.trees = 1;
                x.orders_by_tasks[0] = 1;
                continue;
            }
            for (std::size_t k = i + 1; k <= j; ++k) {
                const IntervalCounts& a = c[i][k - 1];
                const IntervalCounts& b = c[k][j];
                x.trees += a.trees * b.trees;
                for (const auto& [ta, oa] : a.orders_by_tasks)
                    for (const auto& [tb, ob] : b.orders_by_tasks) {
                        Count choose;
                        mpz_bin_uiui(choose.get_mpz_t(), ta + tb, ta);
                        x.orders_by_tasks[ta + tb + 1] += choose * oa * ob;
                    }
            }
            r.largest = std::max(r.largest, x.trees);
            for (const auto& [tasks, orders] : x.orders_by_tasks) r.largest = std::max(r.largest, orders);
        }
    r.trees = c[0][n - 1].trees;
    for (const auto& [tasks, orders] : c[0][n - 1].orders_by_tasks) r.sequences += orders;
    return r;
}

TreeCounts chain_counts(std::size_t n, const std::function<bool(std::size_t, std::size_t)>& goal) {
    Loaded p(testing::chain_product(n));
    AndOrGraph graph(p.feasibility, Mode::assembly);
    IntervalGoals goals(goal);
    SearchSpace space(graph, goals);
    return TreeCounter(space).count(graph.root());
}

TEST(TreeCounter, ChainsWithIntervalGoalsMatchTheIntervalRecurrence) {
    struct Case {
        std::size_t n;
        std::function<bool(std::size_t, std::size_t)> goal;
        bool fits;  // every count of every node within 128 bits
    };
    const Case cases[] = {
        {12, [](std::size_t i, std::size_t j) { return j - i == 1 && i % 3 == 0; }, true},
        {30, [](std::size_t i, std::size_t j) { return j - i == 2; }, true},
        {44, [](std::size_t i, std::size_t j) { return j - i == 1; }, false},  // the orders pass 2^128
        {60, [](std::size_t i, std::size_t j) { return j - i == 3; }, false},
        {72, [](std::size_t i, std::size_t j) { return j - i == 7; }, false},  // the trees too
    };
    for (const Case& k : cases) {
        SCOPED_TRACE(k.n);
        const ChainReference expected = chain_reference(k.n, k.goal);
        EXPECT_EQ(expected.largest < two_to_the_128, k.fits);
        const TreeCounts c = chain_counts(k.n, k.goal);
        EXPECT_EQ(c.trees, expected.trees);
        EXPECT_EQ(c.sequences, expected.sequences);
        EXPECT_NE(c.trees, c.sequences);
    }
}

// Every node's counts fit in 128 bits, but not the sum of the root's orders over its task counts
// (found by a search over such goal sets): the sum alone is done in GMP.
TEST(TreeCounter, SumOfOrdersPassesTheWordLimitWhereNoTermDoes) {
    auto goal = [](std::size_t i, std::size_t j) { return j - i == 1 && i % 4 == 1; };
    const ChainReference expected = chain_reference(36, goal);
    ASSERT_LT(expected.largest, two_to_the_128);
    ASSERT_GT(expected.sequences, two_to_the_128);
    const TreeCounts c = chain_counts(36, goal);
    EXPECT_EQ(c.trees, expected.trees);
    EXPECT_EQ(c.sequences, expected.sequences);
}

// Two fans joined at their hubs: hub A holds a stack of leaves a1..ax, hub B one of b1..by. A
// leaf can only be lifted (+z) off the one below it (a1 off A), so a fan comes apart top down in
// one way; the top leaf of each fan is held down by the other hub, so the product's only first
// task separates the fans (sideways: nothing blocks that). One tree of x + y + 1 tasks, whose
// orders C(x + y, x) are the largest interleaving count of its size; no other count is above 1.
// Parts: A = p0, a1..ax, B = p(x+1), b1..by.
std::string two_fans(std::size_t x, std::size_t y) {
    const std::size_t hub_b = x + 1;
    std::vector<std::pair<std::size_t, std::size_t>> contacts{{0, hub_b}};
    std::string blocking;
    auto block = [&](std::size_t part, std::size_t by, const char* directions) {
        blocking += fmt::format(R"({}{{"part": "p{}", "by": "p{}", "directions": [{}]}})", blocking.empty() ? "" : ", ",
                                part, by, directions);
    };
    for (auto [hub, other, leaves] : {std::tuple{std::size_t{0}, hub_b, x}, std::tuple{hub_b, std::size_t{0}, y}}) {
        for (std::size_t k = 1; k <= leaves; ++k) {
            contacts.emplace_back(hub, hub + k);
            // Under the next leaf: blocked every way but down (and so the next one every way but up).
            if (k < leaves) block(hub + k, hub + k + 1, R"("+x", "-x", "+y", "-y", "+z")");
        }
        if (leaves > 0) {
            block(hub + 1, hub, R"("-z")");
            block(hub + leaves, other, R"("+z")");
        }
    }
    return testing::contact_product(x + y + 2, contacts, fmt::format(R"(, "blocking": [{}])", blocking));
}

TEST(TreeCounter, InterleavingsOfTwoLongHalves) {
    const std::pair<std::size_t, std::size_t> sizes[] = {
        {3, 4}, {65, 66},  // C(131, 65) is 55% of 2^128
        {66, 66},          // C(132, 66) is not in 128 bits
        {250, 10},         // past the triangle of binomials kept (256 rows), and in 128 bits
        {150, 150},        // both
    };
    for (auto [x, y] : sizes) {
        SCOPED_TRACE(::testing::Message() << x << " and " << y << " leaves");
        Loaded p(two_fans(x, y));
        AndOrGraph graph(p.feasibility, Mode::assembly);
        SinglePartGoals goals;
        SearchSpace space(graph, goals);
        Count choose;
        mpz_bin_uiui(choose.get_mpz_t(), x + y, x);
        const TreeCounts c = TreeCounter(space).count(graph.root());
        EXPECT_EQ(c.trees, 1);
        EXPECT_EQ(c.sequences, choose);
        if (x + y < 10) {  // the construction itself, by enumeration
            TreeEnumerator trees(space, graph.root());
            std::size_t listed = 0;
            Count orders = 0;
            while (auto t = trees.next()) {
                ++listed;
                orders += linear_orders(*t);
                EXPECT_EQ(t->task_count(), x + y + 1);
            }
            EXPECT_EQ(listed, 1u);
            EXPECT_EQ(orders, choose);
        }
    }
}

// Trees of a repair's disassembly space, one per root, counted and enumerated.
struct RootCounts {
    Count trees, sequences;
};
std::vector<RootCounts> counted(ReplacePart& r) {
    TreeCounter counter(r.disassembly_space());
    std::vector<RootCounts> out;
    for (NodeId root : r.disassembly_roots()) {
        const TreeCounts c = counter.count(root);
        out.push_back({c.trees, c.sequences});
    }
    return out;
}
std::vector<RootCounts> enumerated(ReplacePart& r) {
    std::vector<RootCounts> out;
    for (NodeId root : r.disassembly_roots()) {
        RootCounts c{0, 0};
        TreeEnumerator trees(r.disassembly_space(), root);
        while (auto t = trees.next()) {
            c.trees += 1;
            c.sequences += linear_orders(*t);
        }
        out.push_back(c);
    }
    return out;
}
void expect_same(const std::vector<RootCounts>& got, const std::vector<RootCounts>& expected) {
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t k = 0; k < got.size(); ++k) {
        EXPECT_EQ(got[k].trees, expected[k].trees) << "root " << k;
        EXPECT_EQ(got[k].sequences, expected[k].sequences) << "root " << k;
    }
}

// Random small products, every part faulty (with and without modules) and pairs of faulty parts
// (whose disassembly trees branch, so that sequences are more than trees).
TEST(TreeCounter, RepairDisassemblyOfRandomProductsMatchesEnumeration) {
    std::size_t cases = 0, branching = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(300); ++seed) {
        const std::string text = reference::random_model_json(seed);
        const Loaded p(text);
        const std::size_t n = p.model.part_count();
        std::vector<PartSet> faulty_sets;
        for (PartIndex i = 0; i < n; ++i) faulty_sets.push_back(PartSet::single(i));
        for (PartIndex i = 1; i < n; ++i) faulty_sets.push_back(PartSet::single(0) | PartSet::single(i));
        for (const PartSet& faulty : faulty_sets)
            for (bool modules : {false, true}) {
                SCOPED_TRACE(::testing::Message() << "seed " << seed << " faulty " << p.model.label(faulty)
                                                  << (modules ? " --modules" : "") << "\n" << text);
                ReplacePart r(p.feasibility, repair_of(faulty, modules));
                const std::vector<RootCounts> got = counted(r);
                const std::vector<RootCounts> expected = enumerated(r);
                expect_same(got, expected);
                ++cases;
                for (const RootCounts& c : expected) branching += c.sequences > c.trees ? 1 : 0;
            }
    }
    EXPECT_GT(cases, testing::scaled(300) * 4);
    EXPECT_GT(branching, testing::scaled(300) / 4);  // the comparison covers trees with more than one order
}

// Disassembly trees of a chain to free part f, with l parts on its left and r on its right: each
// task takes an end chunk off the piece holding f, so a tree is a composition of l (chunk sizes
// from the left end in), one of r, and an interleaving of the two; its one order is its sequence.
Count chain_disassembly_trees(unsigned long l, unsigned long r) {
    auto compositions = [](unsigned long total, unsigned long chunks) -> Count {  // of total into chunks
        if (total == 0) return chunks == 0 ? 1 : 0;
        if (chunks == 0) return 0;
        Count c;
        mpz_bin_uiui(c.get_mpz_t(), total - 1, chunks - 1);
        return c;
    };
    Count trees = 0;
    for (unsigned long a = 0; a <= l; ++a)
        for (unsigned long b = 0; b <= r; ++b) {
            Count interleavings;
            mpz_bin_uiui(interleavings.get_mpz_t(), a + b, a);
            trees += compositions(l, a) * compositions(r, b) * interleavings;
        }
    return trees;
}

TEST(TreeCounter, ChainRepairDisassemblyMatchesClosedForm) {
    // The closed form itself, against enumerated trees.
    for (std::size_t n = 2; n <= 9; ++n) {
        const Loaded p(testing::chain_product(n));
        for (PartIndex f = 0; f < n; ++f) {
            SCOPED_TRACE(::testing::Message() << "chain " << n << " part p" << f);
            ReplacePart r(p.feasibility, repair_of(PartSet::single(f)));
            const Count expected = chain_disassembly_trees(f, n - 1 - f);
            expect_same(enumerated(r), {{expected, expected}});
            expect_same(counted(r), {{expected, expected}});
        }
    }
    // Long chains, whose counts pass 128 bits when the part is far enough from both ends.
    std::size_t past_the_word = 0;
    for (std::size_t n : {100, 150}) {
        const Loaded p(testing::chain_product(n));
        for (PartIndex f : {PartIndex{0}, PartIndex{1}, PartIndex{10}, static_cast<PartIndex>(n / 4),
                            static_cast<PartIndex>(n / 2), static_cast<PartIndex>(n - 1)}) {
            SCOPED_TRACE(::testing::Message() << "chain " << n << " part p" << f);
            ReplacePart r(p.feasibility, repair_of(PartSet::single(f)));
            const Count expected = chain_disassembly_trees(f, n - 1 - f);
            expect_same(counted(r), {{expected, expected}});
            past_the_word += expected > two_to_the_128 ? 1 : 0;
        }
    }
    EXPECT_GE(past_the_word, 4u);
}

}  // namespace
}  // namespace aoplan
