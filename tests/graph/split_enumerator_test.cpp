// The three split generators (naive subset loop, connected growth, MinCutBranch-style fast
// search) give identical AND/OR graphs, counts and plans; count_full_graph, which never stores
// a hyperarc, agrees with the graph and TreeCounter.

#include <algorithm>
#include <cstdint>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/graph/split_enumerator.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "reference/random_model.hpp"
#include "support/closed_forms.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

using testing::catalan;

using testing::Loaded;
using Edges = std::vector<std::pair<std::size_t, std::size_t>>;

constexpr SplitGenerator generators[] = {SplitGenerator::naive, SplitGenerator::connected, SplitGenerator::fast};

std::vector<std::size_t> scrambled(std::size_t n, std::uint64_t seed) {
    std::vector<std::size_t> p(n);
    for (std::size_t i = 0; i < n; ++i) p[i] = i;
    std::mt19937_64 rng(seed);
    for (std::size_t i = n; i > 1; --i) std::swap(p[i - 1], p[rng() % i]);
    return p;
}
std::string scrambled_chain(std::size_t n, std::uint64_t seed) {
    const auto p = scrambled(n, seed);
    Edges e;
    for (std::size_t i = 0; i + 1 < n; ++i) e.emplace_back(p[i], p[i + 1]);
    return testing::contact_product(n, e);
}
std::string scrambled_star(std::size_t n, std::uint64_t seed) {
    const auto p = scrambled(n, seed);
    Edges e;
    for (std::size_t i = 1; i < n; ++i) e.emplace_back(p[0], p[i]);
    return testing::contact_product(n, e);
}
std::string grid(std::size_t rows, std::size_t cols, std::uint64_t seed) {
    const auto p = scrambled(rows * cols, seed);
    Edges e;
    for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < cols; ++c) {
            if (c + 1 < cols) e.emplace_back(p[r * cols + c], p[r * cols + c + 1]);
            if (r + 1 < rows) e.emplace_back(p[r * cols + c], p[(r + 1) * cols + c]);
        }
    return testing::contact_product(rows * cols, e);
}

std::string scrambled_ring(std::size_t n, std::uint64_t seed) {
    const auto p = scrambled(n, seed);
    Edges e;
    for (std::size_t i = 0; i < n; ++i) e.emplace_back(p[i], p[(i + 1) % n]);
    return testing::contact_product(n, e);
}
// A random tree: each part, in a scrambled order, hangs on one placed before it.
std::string random_tree(std::size_t n, std::uint64_t seed) {
    const auto p = scrambled(n, seed);
    std::mt19937_64 rng(seed + 1);
    Edges e;
    for (std::size_t i = 1; i < n; ++i) e.emplace_back(p[rng() % i], p[i]);
    return testing::contact_product(n, e);
}
// Three paths of `leg` parts hanging on one hub, parts scrambled: taking the hub into C leaves
// a complement of two components, the case where the fast search has to find components.
std::string spider(std::size_t leg, std::uint64_t seed) {
    const std::size_t n = 3 * leg + 1;
    const auto p = scrambled(n, seed);  // p[0] is the hub, leg k is p[1 + k leg .. (k + 1) leg]
    Edges e;
    for (std::size_t k = 0; k < 3; ++k)
        for (std::size_t i = 0; i < leg; ++i) e.emplace_back(i == 0 ? p[0] : p[1 + k * leg + i - 1], p[1 + k * leg + i]);
    return testing::contact_product(n, e);
}

// A graph as sets: its nodes, and its hyperarcs as (parent, first, second).
struct GraphSets {
    std::set<std::vector<PartIndex>> nodes;
    std::set<std::tuple<std::vector<PartIndex>, std::vector<PartIndex>, std::vector<PartIndex>>> arcs;
    std::set<std::tuple<std::vector<PartIndex>, std::vector<PartIndex>>> splits;  // every admissible split met
    Count trees, sequences;
    std::set<std::vector<std::tuple<std::vector<PartIndex>, std::vector<PartIndex>>>> plans;
    bool operator==(const GraphSets&) const = default;
};

GraphSets graph_sets(Feasibility& f, Mode mode, SplitGenerator g, const std::optional<Pieces>& pieces, bool plans) {
    GraphSettings settings;
    settings.generator = g;
    f.set_graph_settings(settings);
    AndOrGraph graph(f, mode, pieces);
    graph.expand_all();
    GraphSets out;
    for (NodeId n = 0; n < graph.node_count(); ++n) {
        out.nodes.insert(graph.parts(n).indices());
        for (const Split& s : graph.admissible_splits(n)) {
            EXPECT_TRUE(s.first.contains(graph.parts(n).lowest()));
            EXPECT_EQ(s.first | s.second, graph.parts(n));
            EXPECT_FALSE(s.first.intersects(s.second));
            out.splits.emplace(s.first.indices(), s.second.indices());
        }
    }
    for (std::size_t k = 0; k < graph.hyperarc_count(); ++k) {
        const Hyperarc& h = graph.hyperarc(k);
        out.arcs.emplace(graph.parts(h.parent).indices(), graph.parts(h.first).indices(), graph.parts(h.second).indices());
    }
    EXPECT_EQ(out.arcs.size(), graph.hyperarc_count()) << "a hyperarc produced twice";
    std::unique_ptr<GoalSet> goals;
    if (pieces) goals = std::make_unique<PieceGoals>(graph.pieces());
    else goals = std::make_unique<SinglePartGoals>();
    SearchSpace space(graph, *goals);
    const TreeCounts c = TreeCounter(space).count(graph.root());
    out.trees = c.trees;
    out.sequences = c.sequences;
    if (plans && c.trees <= 3000) {  // all of them: the generators list them in different orders
        TreeEnumerator trees(space, graph.root());
        for (;;) {
            auto t = trees.next();
            if (!t) break;
            std::vector<std::tuple<std::vector<PartIndex>, std::vector<PartIndex>>> tasks;
            for (const auto& v : t->vertices)
                if (v.arc != SolutionTree::tip) {
                    const Hyperarc& h = graph.hyperarc(v.arc);
                    tasks.emplace_back(graph.parts(h.first).indices(), graph.parts(h.second).indices());
                }
            std::sort(tasks.begin(), tasks.end());
            EXPECT_TRUE(out.plans.insert(tasks).second) << "a plan produced twice";
        }
    }
    // The counting pass, without a stored graph: over single parts, or over the pieces when
    // they are connected (it refuses others).
    const bool connected = !pieces || std::all_of(pieces->all().begin(), pieces->all().end(), [&](const PartSet& p) {
        return p.size() == 1 || f.connected(p);
    });
    if (!connected) {
        EXPECT_THROW((void)count_pieces_graph(f, mode, *pieces), std::invalid_argument);
    } else {
        const GraphCounts counted = pieces ? count_pieces_graph(f, mode, *pieces) : count_full_graph(f, mode);
        EXPECT_EQ(counted.nodes, graph.node_count());
        EXPECT_EQ(counted.hyperarcs, graph.hyperarc_count());
        EXPECT_EQ(counted.trees, c.trees);
        EXPECT_EQ(counted.sequences, c.sequences);
    }
    return out;
}

void expect_same(const std::string& text, const std::optional<std::vector<PartSet>>& piece_list = std::nullopt,
                 bool plans = true) {
    Loaded p(text);
    for (Mode mode : {Mode::assembly, Mode::disassembly}) {
        std::optional<Pieces> pieces;
        if (piece_list) pieces = Pieces(p.model.part_count(), *piece_list);
        const GraphSets reference = graph_sets(p.feasibility, mode, SplitGenerator::naive, pieces, plans);
        for (SplitGenerator g : generators) {
            SCOPED_TRACE(static_cast<int>(g));
            const GraphSets other = graph_sets(p.feasibility, mode, g, pieces, plans);
            EXPECT_EQ(other.nodes, reference.nodes);
            EXPECT_EQ(other.arcs, reference.arcs);
            EXPECT_EQ(other.splits, reference.splits);
            EXPECT_EQ(other.trees, reference.trees);
            EXPECT_EQ(other.sequences, reference.sequences);
            EXPECT_EQ(other.plans, reference.plans);
        }
    }
}

// The pieces of consecutive parts in `order`, `size` at a time.
std::vector<PartSet> runs(const std::vector<std::size_t>& order, std::size_t size) {
    std::vector<PartSet> out;
    for (std::size_t i = 0; i < order.size(); i += size) {
        PartSet s;
        for (std::size_t j = i; j < std::min(order.size(), i + size); ++j) s.insert(order[j]);
        out.push_back(s);
    }
    return out;
}

TEST(SplitEnumerator, RandomProductsGiveIdenticalGraphs) {
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
        SCOPED_TRACE(seed);
        expect_same(reference::random_model_json(seed));
    }
}

TEST(SplitEnumerator, LargerRandomProductsGiveIdenticalGraphs) {
    reference::RandomModelOptions o;
    o.min_parts = 8;
    o.max_parts = 10;
    for (std::uint64_t seed = 0; seed < 6; ++seed) {
        SCOPED_TRACE(seed);
        expect_same(reference::random_model_json(seed, o), std::nullopt, false);
    }
}

TEST(SplitEnumerator, RandomProductsWithPieces) {
    // Random groups of parts as pieces, connected or not (a disconnected piece takes the
    // reference path of the fast generator).
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        SCOPED_TRACE(seed);
        const std::string text = reference::random_model_json(seed);
        const Loaded p(text);
        const auto order = scrambled(p.model.part_count(), seed);
        expect_same(text, runs(order, 1 + seed % 3));
    }
}

TEST(SplitEnumerator, ChainsWithScrambledPartOrder) {
    for (std::size_t n : {2, 3, 5, 8, 11}) {
        for (std::uint64_t seed = 0; seed < 4; ++seed) {
            SCOPED_TRACE(n * 100 + seed);
            expect_same(scrambled_chain(n, seed), std::nullopt, n <= 8);
        }
    }
}

TEST(SplitEnumerator, StarsGridsAndCompleteProducts) {
    for (std::size_t n : {3, 6, 9}) expect_same(scrambled_star(n, n), std::nullopt, n <= 6);
    expect_same(grid(2, 3, 1));
    expect_same(grid(3, 3, 2), std::nullopt, false);
    expect_same(grid(3, 4, 3), std::nullopt, false);
    for (std::size_t n : {1, 2, 4, 7}) expect_same(testing::complete_product(n), std::nullopt, n <= 5);
}

TEST(SplitEnumerator, ProductsWithPieces) {
    // Dominoes of a scrambled grid, runs of a scrambled chain, groups of a complete product.
    const auto g = scrambled(12, 5);
    std::vector<PartSet> dominoes;
    for (std::size_t r = 0; r < 3; ++r)
        for (std::size_t c = 0; c < 4; c += 2) {
            PartSet s;
            s.insert(g[r * 4 + c]);
            s.insert(g[r * 4 + c + 1]);
            dominoes.push_back(s);
        }
    expect_same(grid(3, 4, 5), dominoes);
    const auto c = scrambled(10, 7);
    std::vector<std::size_t> along(c.begin(), c.end());
    expect_same(scrambled_chain(10, 7), runs(along, 2));
    expect_same(scrambled_chain(10, 7), runs(along, 3));
    expect_same(testing::complete_product(8), runs(scrambled(8, 9), 3));
}

TEST(SplitEnumerator, FastIsOutputLinearOnAChainWithTheLowestPartInTheMiddle) {
    // The chain p1 - p2 - ... - p0 - ... : the connected growth meets every connected set
    // holding p0, the fast search only the splits.
    const std::size_t n = 101;
    Edges e;
    std::vector<std::size_t> order;
    for (std::size_t i = 1; i <= n / 2; ++i) order.push_back(i);
    order.push_back(0);
    for (std::size_t i = n / 2 + 1; i < n; ++i) order.push_back(i);
    for (std::size_t i = 0; i + 1 < n; ++i) e.emplace_back(order[i], order[i + 1]);
    const Loaded p(testing::contact_product(n, e));
    const Pieces singles = Pieces::singletons(n);
    const SplitEnumerator fast(p.feasibility, singles, SplitGenerator::fast);
    const SplitEnumerator grown(p.feasibility, singles, SplitGenerator::connected);
    const auto a = fast.admissible_splits(p.model.all_parts());
    const auto b = grown.admissible_splits(p.model.all_parts());
    EXPECT_EQ(a.size(), n - 1);
    EXPECT_EQ(b.size(), n - 1);
}

TEST(SplitEnumerator, RingsTreesAndSpidersGiveIdenticalGraphs) {
    // Complements that fall apart when a piece is taken (trees, the hub of a spider) and ones
    // that never do (rings), against the subset loop.
    for (std::size_t n : {3, 4, 6, 9, 12}) expect_same(scrambled_ring(n, n), std::nullopt, n <= 6);
    for (std::size_t n : {5, 8, 11, 14})
        for (std::uint64_t seed = 0; seed < 3; ++seed) {
            SCOPED_TRACE(n * 100 + seed);
            expect_same(random_tree(n, seed), std::nullopt, n <= 8);
        }
    for (std::size_t leg : {1, 2, 3}) expect_same(spider(leg, leg), std::nullopt, leg <= 2);
}

// The splits of `s` as sorted index lists.
std::vector<std::pair<std::vector<PartIndex>, std::vector<PartIndex>>> split_list(const SplitEnumerator& e, const PartSet& s) {
    std::vector<std::pair<std::vector<PartIndex>, std::vector<PartIndex>>> out;
    e.for_each_split(s, [&](const PartSet& a, const PartSet& b) { out.emplace_back(a.indices(), b.indices()); });
    std::sort(out.begin(), out.end());
    return out;
}

// Fast against connected growth on the whole product and on the two halves of `pairs` of its
// splits (the growth walks every connected set holding the lowest part: too slow for every
// node of these sizes).
void expect_fast_matches_growth(const std::string& text, std::size_t pairs) {
    const Loaded p(text);
    const std::size_t n = p.model.part_count();
    const Pieces singles = Pieces::singletons(n);
    const SplitEnumerator fast(p.feasibility, singles, SplitGenerator::fast);
    const SplitEnumerator grown(p.feasibility, singles, SplitGenerator::connected);
    std::vector<PartSet> nodes{p.model.all_parts()};
    const auto root = fast.admissible_splits(p.model.all_parts());
    const std::size_t every = root.size() / pairs + 1;
    for (std::size_t k = every / 2; k < root.size(); k += every) {
        nodes.push_back(root[k].first);
        nodes.push_back(root[k].second);
    }
    for (const PartSet& s : nodes) {
        SCOPED_TRACE(s.size());
        EXPECT_EQ(split_list(fast, s), split_list(grown, s));
    }
}

TEST(SplitEnumerator, FastMatchesGrowthBeyondOneWord) {
    // Four-word sets (65 to 256 parts) and general ones beyond, with scrambled part orders.
    const std::size_t pairs = testing::scaled(4);
    expect_fast_matches_growth(scrambled_chain(150, 11), pairs);
    expect_fast_matches_growth(scrambled_ring(130, 12), pairs);
    expect_fast_matches_growth(spider(25, 13), pairs);
    expect_fast_matches_growth(scrambled_chain(270, 14), (pairs + 1) / 2);
    expect_fast_matches_growth(scrambled_ring(260, 15), (pairs + 1) / 2);
}

// Fast against connected growth on connected sets of 2 to 14 parts grown at random from
// `start` (a random part when npos).
void expect_fast_matches_growth_on_small_nodes(const std::string& text, PartIndex start, std::uint64_t seed) {
    const Loaded p(text);
    const std::size_t n = p.model.part_count();
    const Pieces singles = Pieces::singletons(n);
    const SplitEnumerator fast(p.feasibility, singles, SplitGenerator::fast);
    const SplitEnumerator grown(p.feasibility, singles, SplitGenerator::connected);
    std::mt19937_64 rng(seed);
    for (std::uint64_t k = 0; k < testing::scaled(40); ++k) {
        PartSet s = PartSet::single(start == PartSet::npos ? rng() % n : start);
        const std::size_t size = 2 + rng() % 13;
        while (s.size() < size) {
            PartSet around;
            s.for_each([&](PartIndex i) { around |= p.feasibility.neighbors(i); });
            around -= s;
            const auto candidates = around.indices();
            s.insert(candidates[rng() % candidates.size()]);
        }
        SCOPED_TRACE(k);
        const auto a = split_list(fast, s);
        EXPECT_EQ(a, split_list(grown, s));
        EXPECT_GE(a.size(), s.size() - 1);  // at least the splits of a spanning tree
    }
}

TEST(SplitEnumerator, FastMatchesGrowthOnSmallNodesOfLargeProducts) {
    // Two-dimensional complements (3 x 30 and 3 x 90 grids) and the hub of a 271-part spider,
    // in four-word and general sets.
    expect_fast_matches_growth_on_small_nodes(grid(3, 30, 30), PartSet::npos, 30);
    expect_fast_matches_growth_on_small_nodes(grid(3, 90, 90), PartSet::npos, 90);
    expect_fast_matches_growth_on_small_nodes(spider(90, 16), scrambled(271, 16)[0], 16);
}

TEST(GraphCounter, ClosedFormsWithoutMaterialising) {
    // Complete, chain, star of DESIGN §8, beyond what the materialised graph needs to be.
    {
        const Loaded p(testing::complete_product(14));
        const GraphCounts c = count_full_graph(p.feasibility, Mode::assembly);
        EXPECT_EQ(c.nodes, (1u << 14) - 1);
        EXPECT_EQ(Count(c.hyperarcs), (Count(4782969) - Count(32768) + 1) / 2);  // (3^14 - 2^15 + 1) / 2
        Count f;
        mpz_fac_ui(f.get_mpz_t(), 14);
        Count g;
        mpz_fac_ui(g.get_mpz_t(), 13);
        EXPECT_EQ(c.sequences, f * g / Count(8192));
        Count dfact = 1;
        for (long k = 25; k > 1; k -= 2) dfact *= k;
        EXPECT_EQ(c.trees, dfact);
    }
    {
        const std::size_t n = 100;  // more than 64 parts; counts past 128 bits
        const Loaded p(testing::chain_product(n));
        const GraphCounts c = count_full_graph(p.feasibility, Mode::assembly);
        EXPECT_EQ(c.nodes, n * (n + 1) / 2);
        EXPECT_EQ(c.hyperarcs, (n * n * n - n) / 6);
        Count cat;
        mpz_bin_uiui(cat.get_mpz_t(), 2 * (n - 1), n - 1);
        EXPECT_EQ(c.trees, cat / Count(static_cast<unsigned long>(n)));
        Count f;
        mpz_fac_ui(f.get_mpz_t(), n - 1);
        EXPECT_EQ(c.sequences, f);
    }
    {
        const std::size_t n = 12;
        const Loaded p(scrambled_star(n, 3));
        const GraphCounts c = count_full_graph(p.feasibility, Mode::disassembly);
        EXPECT_EQ(c.nodes, n + (1u << (n - 1)) - 1);
        EXPECT_EQ(c.hyperarcs, (n - 1) << (n - 2));
        Count f;
        mpz_fac_ui(f.get_mpz_t(), n - 1);
        EXPECT_EQ(c.trees, f);
        EXPECT_EQ(c.sequences, f);
    }
}

TEST(GraphCounter, ClosedFormsOfScrambledChainsRingsAndSpiders) {
    // The default (fast) generator on four-word sets, the part order scrambled so that the
    // lowest part sits anywhere on the chain or ring.
#ifdef AOPLAN_SANITIZED
    const std::size_t chain_parts = 90, ring_parts = 70, leg = 22;
#else
    const std::size_t chain_parts = 160, ring_parts = 120, leg = 30;
#endif
    {
        const std::size_t n = chain_parts;
        const Loaded p(scrambled_chain(n, 21));
        const GraphCounts c = count_full_graph(p.feasibility, Mode::assembly);
        EXPECT_EQ(c.nodes, n * (n + 1) / 2);
        EXPECT_EQ(c.hyperarcs, (n * n * n - n) / 6);
        EXPECT_EQ(c.trees, catalan(n - 1));
        Count f;
        mpz_fac_ui(f.get_mpz_t(), n - 1);
        EXPECT_EQ(c.sequences, f);
    }
    {
        // Ring of n parts: its n(n-1) arcs are chains, and the whole ring splits at any two of
        // its n contacts: n(n-1)/2 splits, sum of Catalan(a-1) Catalan(n-a-1) over them =
        // n Catalan(n-1) / 2 trees; each split's sequences interleave to (n-2)!, so n!/2.
        const std::size_t n = ring_parts;
        const Loaded p(scrambled_ring(n, 22));
        const GraphCounts c = count_full_graph(p.feasibility, Mode::disassembly);
        EXPECT_EQ(c.nodes, n * (n - 1) + 1);
        EXPECT_EQ(c.hyperarcs, n * (n - 1) * (n - 1) / 2);
        EXPECT_EQ(c.trees, Count(static_cast<unsigned long>(n)) * catalan(n - 1) / 2);
        Count f;
        mpz_fac_ui(f.get_mpz_t(), n);
        EXPECT_EQ(c.sequences, f / 2);
    }
    {
        // Spider with legs of L parts: (L+1)^3 connected sets hold the hub, 3 L(L+1)/2 lie in a
        // leg; a tree node of k parts has k - 1 splits.
        const std::size_t L = leg, n = 3 * L + 1;
        const Loaded p(spider(L, 23));
        ASSERT_GT(n, 64u);
        const GraphCounts c = count_full_graph(p.feasibility, Mode::assembly);
        EXPECT_EQ(c.nodes, (L + 1) * (L + 1) * (L + 1) + 3 * L * (L + 1) / 2);
        EXPECT_EQ(c.hyperarcs, 3 * (L + 1) * (L + 1) * L * (L + 1) / 2 + 3 * (L * L * L - L) / 6);
    }
}

// The tasks of a node, tested on words as the splits come (what AndOrGraph expands with),
// against every split judged by Feasibility::is_task, in both modes, on random products with
// annotations, unstable sets, permanent attachments and resources, some made larger than 64
// parts by a chain hung on (four-word sets). A replan forbids tasks after the graphs exist, so
// half the products forbid a few of their tasks once the enumerator has been built.
TEST(SplitEnumerator, TasksAreTheSplitsThatAreTasks) {
    std::size_t tasks_seen = 0, forbidden_seen = 0;
    for (std::uint64_t seed = 0; seed < 150; ++seed) {
        SCOPED_TRACE(seed);
        std::string text = reference::random_model_json(seed);
        Loaded p(text);
        if (seed % 5 == 4) {
            // Its contacts with a 70-part chain hung on its first part, random blocking along
            // the axes and a permanent attachment on the chain.
            Edges e;
            const std::size_t n = p.model.part_count(), total = n + 70;
            for (const Contact& c : p.model.contacts) e.emplace_back(c.first, c.second);
            e.emplace_back(0, n);
            for (std::size_t i = n; i + 1 < total; ++i) e.emplace_back(i, i + 1);
            std::mt19937_64 rng(seed);
            static const char* axes[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
            std::string blocking;
            for (std::size_t k = 0; k < 3 * total; ++k) {
                const std::size_t a = rng() % total, b = rng() % total, d = rng() % 6, d2 = (d + 1 + rng() % 5) % 6;
                if (a == b) continue;
                blocking += fmt::format("{}{{\"part\": \"p{}\", \"by\": \"p{}\", \"directions\": [\"{}\", \"{}\"]}}",
                                        blocking.empty() ? "" : ", ", a, b, axes[d], axes[d2]);
            }
            text = testing::contact_product(
                total, e,
                fmt::format(R"(, "blocking": [{}], "attachments": [{{"id": "weld", "parts": ["p{}", "p{}"], "permanent": true}}])",
                            blocking, n + 3, n + 4));
        }
        Loaded l(text);
        const SplitEnumerator splits(l.feasibility, Pieces::singletons(l.feasibility.part_count()));
        std::vector<PartSet> nodes;
        {
            AndOrGraph g(l.feasibility, Mode::assembly);
            if (l.feasibility.part_count() <= 12) g.expand_all();
            for (NodeId n = 0; n < g.node_count() && nodes.size() < 400; ++n) nodes.push_back(g.parts(n));
            if (g.node_count() == 1) nodes.push_back(g.parts(g.root()));
        }
        if (seed % 2 == 1)
            for (const PartSet& s : nodes) {
                const auto all = splits.admissible_splits(s);
                for (std::size_t k = 0; k < all.size(); k += 3) {
                    l.feasibility.forbid(all[k].first, all[k].second, k % 2 == 0 ? Mode::assembly : Mode::disassembly);
                    ++forbidden_seen;
                }
            }
        for (Mode mode : {Mode::assembly, Mode::disassembly})
            for (const PartSet& s : nodes) {
                std::vector<Split> want, got;
                splits.for_each_split(s, [&](const PartSet& a, const PartSet& b) {
                    if (l.feasibility.is_task(a, b, mode)) want.push_back({a, b});
                });
                splits.for_each_task(s, mode, [&](const PartSet& a, const PartSet& b) { got.push_back({a, b}); });
                ASSERT_EQ(got.size(), want.size());
                for (std::size_t k = 0; k < got.size(); ++k) {
                    EXPECT_EQ(got[k].first, want[k].first);
                    EXPECT_EQ(got[k].second, want[k].second);
                }
                tasks_seen += got.size();
            }
    }
    EXPECT_GT(tasks_seen, 1000u);
    EXPECT_GT(forbidden_seen, 100u);
}

}  // namespace
}  // namespace aoplan
