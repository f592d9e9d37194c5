// The size bound behind the memory estimate (loose_parts, graph_counter.hpp): every set of the
// loose parts can come off, so the full graph has at least 2^k nodes. Held against closed forms
// and against the brute-force reference's node count on random products.

#include <cmath>
#include <cstdint>

#include <gtest/gtest.h>

#include "aoplan/feasibility/pieces.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_model.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace {

using aoplan::testing::Loaded;

TEST(LoosePartsTest, ClosedForms) {
    // The star's hub holds every other part, each free along every direction: all n - 1 come
    // off in any combination (2^(n-1) sets with the hub, and the n - 1 single parts).
    for (std::size_t n : {3, 5, 9}) {
        const Loaded star(aoplan::testing::star_product(n));
        EXPECT_EQ(aoplan::loose_parts(star.feasibility), n - 1) << n;
        EXPECT_EQ(aoplan::count_full_graph(star.feasibility, aoplan::Mode::assembly).nodes, (std::size_t{1} << (n - 1)) + n - 1);
    }
    // A chain's two ends (a chain is its own spanning tree).
    EXPECT_EQ(aoplan::loose_parts(Loaded(aoplan::testing::chain_product(7)).feasibility), 2u);
    // The complete product: every part but the hub.
    EXPECT_EQ(aoplan::loose_parts(Loaded(aoplan::testing::complete_product(12)).feasibility), 11u);
}

TEST(LoosePartsTest, RulesThatTieAPartDownRemoveIt) {
    // p1 fastened, p2 blocked along every direction by p0 (contact with an empty free list),
    // p3 the fixture: only p4 is loose.
    const std::string model = R"({"parts": [{"id": "p0"}, {"id": "p1"}, {"id": "p2"}, {"id": "p3"}, {"id": "p4"}],
        "contacts": [{"parts": ["p0", "p1"]}, {"parts": ["p0", "p2"], "free": []}, {"parts": ["p0", "p3"]},
                     {"parts": ["p0", "p4"]}],
        "attachments": [{"id": "s", "type": "screw", "parts": ["p0", "p1"]}],
        "fixture": "p3"})";
    EXPECT_EQ(aoplan::loose_parts(Loaded(model).feasibility), 1u);
    // Under gravity a part's removal depends on what holds the rest up: no bound.
    const std::string upright = R"({"parts": [{"id": "p0"}, {"id": "p1"}, {"id": "p2"}],
        "contacts": [{"parts": ["p0", "p1"]}, {"parts": ["p0", "p2"]}], "gravity": "-z"})";
    EXPECT_EQ(aoplan::loose_parts(Loaded(upright).feasibility), 0u);
}

// The one-thread depth-first pass (count_pieces_graph over single parts) on the star of 19
// parts, whose 262,162 nodes take its node arrays and table past a huge page
// (search/huge_pages.hpp) as they grow: each set holding the hub comes apart by taking off any
// one of its leaves, so a set of k parts has (k - 1)! trees, each with one sequence.
TEST(GraphCounter, TheOneThreadPassOnAStarPastAHugePageMatchesClosedForms) {
    const std::size_t n = 19;
    const Loaded star(aoplan::testing::star_product(n));
    const aoplan::GraphCounts c = aoplan::count_pieces_graph(star.feasibility, aoplan::Mode::assembly, aoplan::Pieces::singletons(n));
    aoplan::Count factorial = 1;
    for (std::size_t k = 2; k < n; ++k) factorial *= static_cast<unsigned long>(k);
    EXPECT_EQ(c.nodes, (std::size_t{1} << (n - 1)) + n - 1);
    EXPECT_EQ(c.hyperarcs, (n - 1) << (n - 2));
    EXPECT_EQ(c.trees, factorial);
    EXPECT_EQ(c.sequences, factorial);
}

TEST(LoosePartsTest, NeverAboveTheReferenceNodeCount) {
    aoplan::reference::RandomModelOptions options;
    options.max_parts = 8;
    std::size_t bounded = 0;
    for (std::uint64_t seed = 0; seed < aoplan::testing::scaled(2000); ++seed) {
        const Loaded l(aoplan::reference::random_model_json(seed, options));
        const std::size_t k = aoplan::loose_parts(l.feasibility);
        if (k == 0) continue;
        ++bounded;
        for (aoplan::Mode mode : {aoplan::Mode::assembly, aoplan::Mode::disassembly}) {
            const std::size_t nodes = aoplan::reference::reachable_nodes(l.model, mode, l.feasibility.resources()).size();
            EXPECT_GE(nodes, std::size_t{1} << k) << "seed " << seed;
        }
    }
    EXPECT_GT(bounded, aoplan::testing::scaled(2000) / 20);  // the bound was put to the test
}

}  // namespace
