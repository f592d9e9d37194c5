// Any number of threads gives the same results (issue: "identical graphs, counts and plans for
// any thread count"): count_full_graph against the brute-force reference and the closed forms
// of DESIGN §8 for 1 to 4 threads, on every kind of node table (subset array up to 20 parts,
// sharded hash tables of words, four-word sets and general sets beyond), through the 128-bit to
// GMP fall-back; and the limits stop a parallel pass as they stop one.

#include <atomic>
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_model.hpp"
#include "support/closed_forms.hpp"
#include "support/loaded.hpp"
#include "support/materialised.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

using testing::catalan;
using testing::factorial;

namespace ref = aoplan::reference;
using testing::Loaded;

GraphCounts counted(Feasibility& f, Mode mode, std::size_t threads, SplitGenerator g = SplitGenerator::fast) {
    GraphSettings settings;
    settings.threads = threads;
    settings.generator = g;
    f.set_graph_settings(settings);
    return count_full_graph(f, mode);
}

void expect_counts(const GraphCounts& c, const ref::GraphCounts& expected) {
    EXPECT_EQ(c.nodes, expected.nodes);
    EXPECT_EQ(c.hyperarcs, expected.hyperarcs);
    EXPECT_EQ(c.trees, expected.trees);
    EXPECT_EQ(c.sequences, expected.sequences);
}

// The counts of the materialised graph (AndOrGraph + TreeCounter, one thread), which share no
// code with the counting passes.
ref::GraphCounts materialised_counts(Feasibility& f, Mode mode) {
    f.set_graph_settings({});
    const testing::MaterialisedCounts c = testing::materialised_counts(f, mode);
    return {c.nodes, c.hyperarcs, c.trees, c.sequences};
}

TEST(Threads, CountsOfRandomProductsAgreeWithTheReference) {
    // Small products against the brute-force reference; larger ones, where threads really meet,
    // against the materialised graph (the reference lists trees, too slow past ~8 parts).
    std::size_t with_plans = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(240); ++seed) {
        ref::RandomModelOptions options;
        const bool large = seed % 3 == 2;
        if (large) {
            options.min_parts = 9;
            options.max_parts = 13;
            options.extra_contact_probability = 0.5;
        }
        const std::string text = ref::random_model_json(seed, options);
        Loaded p(text);
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " " << to_string(mode) << "\n" << text);
            const ref::GraphCounts expected =
                large ? materialised_counts(p.feasibility, mode) : ref::full_counts(p.model, mode, p.model.resources);
            with_plans += expected.trees > 0 ? 1 : 0;
            for (std::size_t threads : {1, 2, 3, 4}) {
                SCOPED_TRACE(threads);
                expect_counts(counted(p.feasibility, mode, threads), expected);
            }
            if (::testing::Test::HasFailure()) return;
        }
    }
    EXPECT_GT(with_plans, testing::scaled(240) / 2);
}


TEST(Threads, ClosedFormsOnEveryNodeTable) {
    for (std::size_t threads : {2, 3}) {
        SCOPED_TRACE(threads);
        {  // the subset array; sequences beyond 64 bits
            const std::size_t n = testing::scaled(4) == 1 ? 11 : 13;
            Loaded p(testing::complete_product(n));
            const GraphCounts c = counted(p.feasibility, Mode::assembly, threads);
            Count pow3;
            mpz_ui_pow_ui(pow3.get_mpz_t(), 3, n);
            Count dfact = 1;
            for (long k = 2 * static_cast<long>(n) - 3; k > 1; k -= 2) dfact *= k;
            EXPECT_EQ(c.nodes, (std::size_t{1} << n) - 1);
            EXPECT_EQ(Count(c.hyperarcs), (pow3 - Count(1ul << (n + 1)) + 1) / 2);
            EXPECT_EQ(c.trees, dfact);
            EXPECT_EQ(c.sequences, factorial(n) * factorial(n - 1) / Count(1ul << (n - 1)));
        }
        // Word shards, four-word shards, general sets (one thread count: long chains are slow to
        // split); GMP past 34 parts.
        for (std::size_t n : {40, 100, 257}) {
            if (n > 256 && threads != 2) continue;
            SCOPED_TRACE(n);
            Loaded p(testing::chain_product(n));
            const GraphCounts c = counted(p.feasibility, Mode::disassembly, threads);
            EXPECT_EQ(c.nodes, n * (n + 1) / 2);
            EXPECT_EQ(c.hyperarcs, (n * n * n - n) / 6);
            EXPECT_EQ(c.trees, catalan(n - 1));
            EXPECT_EQ(c.sequences, factorial(n - 1));
        }
        {
            const std::size_t n = 12;
            Loaded p(testing::star_product(n));
            const GraphCounts c = counted(p.feasibility, Mode::assembly, threads, SplitGenerator::connected);
            EXPECT_EQ(c.nodes, n + (1u << (n - 1)) - 1);
            EXPECT_EQ(c.hyperarcs, (n - 1) << (n - 2));
            EXPECT_EQ(c.trees, factorial(n - 1));
            EXPECT_EQ(c.sequences, factorial(n - 1));
        }
    }
}

TEST(Threads, LimitsStopAParallelCount) {
    Loaded p(testing::complete_product(12));
    GraphSettings settings;
    settings.threads = 2;
    settings.max_nodes = 100;
    p.feasibility.set_graph_settings(settings);
    try {
        (void)count_full_graph(p.feasibility, Mode::assembly);
        ADD_FAILURE() << "the node limit did not stop the count";
    } catch (const LimitExceeded& e) {
        EXPECT_EQ(e.kind(), LimitExceeded::Kind::nodes);
        EXPECT_NE(std::string(e.what()).find("the node limit (100) was reached after 100 nodes"), std::string::npos) << e.what();
    }
    std::atomic<bool> interrupted{true};
    settings.max_nodes = 0;
    settings.stop = TerminationCondition(Deadline(), &interrupted);
    p.feasibility.set_graph_settings(settings);
    EXPECT_THROW(
        {
            try {
                (void)count_full_graph(p.feasibility, Mode::assembly);
            } catch (const LimitExceeded& e) {
                EXPECT_EQ(e.kind(), LimitExceeded::Kind::interrupted);
                throw;
            }
        },
        LimitExceeded);
}

}  // namespace
}  // namespace aoplan
