// Any number of threads gives the same results (issue: "identical graphs, counts and plans for
// any thread count"): count_full_graph against the brute-force reference and the closed forms
// of DESIGN §8 for 1 to 4 threads, on every kind of node table (subset array up to 20 parts,
// sharded hash tables of words, four-word sets and general sets beyond), through the 128-bit to
// GMP fall-back; the limits stop a parallel pass as they stop one; and the team of threads
// the passes run on runs each job once on every thread.

#include <atomic>
#include <algorithm>
#include <cstdint>
#include <map>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "reference/brute_force.hpp"
#include "search/thread_team.hpp"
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

// Where there is no plan, the pass names dead ends (GraphCounts::dead_ends): each a
// subassembly of the graph with no task at all, reached from the whole product through
// subassemblies without a tree, the first one as near the whole product as any dead end is;
// checked by a breadth-first walk of the lazily built graph and its SearchSpace, which share no
// code with the passes, for 1 to 3 threads.
TEST(Threads, DeadEndsOfProductsWithoutAPlanAreTheNearest) {
    std::size_t checked = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(240); ++seed) {
        ref::RandomModelOptions options;
        if (seed % 3 == 2) {
            options.min_parts = 9;
            options.max_parts = 12;
        }
        const std::string text = ref::random_model_json(seed, options);
        Loaded p(text);
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " " << to_string(mode) << "\n" << text);
            p.feasibility.set_graph_settings({});
            AndOrGraph graph(p.feasibility, mode);
            SinglePartGoals goals;
            SearchSpace space(graph, goals);
            if (space.solvable(graph.root())) continue;
            // Tasks from the root to every subassembly without a tree, through such subassemblies.
            std::map<NodeId, std::size_t> distance{{graph.root(), 0}};
            std::vector<NodeId> queue{graph.root()};
            std::size_t nearest = SIZE_MAX;
            for (std::size_t k = 0; k < queue.size(); ++k) {
                const NodeId n = queue[k];
                const ArcRange arcs = graph.hyperarcs(n);
                if (arcs.begin == arcs.end) nearest = std::min(nearest, distance[n]);
                for (std::size_t a = arcs.begin; a < arcs.end; ++a)
                    for (NodeId c : {graph.hyperarc(a).first, graph.hyperarc(a).second})
                        if (!space.solvable(c) && distance.emplace(c, distance[n] + 1).second) queue.push_back(c);
            }
            ASSERT_NE(nearest, SIZE_MAX);
            ++checked;
            for (std::size_t threads : {1, 2, 3}) {
                SCOPED_TRACE(threads);
                const GraphCounts c = counted(p.feasibility, mode, threads);
                ASSERT_EQ(c.trees, 0);
                ASSERT_FALSE(c.dead_ends.empty());
                for (std::size_t k = 0; k < c.dead_ends.size(); ++k) {
                    const std::optional<NodeId> n = graph.find(c.dead_ends[k]);
                    ASSERT_TRUE(n);
                    ASSERT_TRUE(distance.count(*n)) << "not reached through subassemblies without a tree";
                    EXPECT_GT(c.dead_ends[k].size(), 1u);
                    EXPECT_EQ(graph.hyperarcs(*n).begin, graph.hyperarcs(*n).end) << "has a task";
                    if (k == 0) {
                        EXPECT_EQ(distance[*n], nearest);
                    }
                    for (std::size_t j = 0; j < k; ++j) EXPECT_NE(c.dead_ends[j], c.dead_ends[k]);
                }
            }
            if (::testing::Test::HasFailure()) return;
        }
    }
    EXPECT_GT(checked, testing::scaled(240) / 10);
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

// A narrow random product of n parts (each part touches one of the two before it, and a few
// parts two or three further on) with random blocking along pairs of axes: few enough
// connected sets to count in milliseconds past 20 parts, and often no plan.
std::string narrow_product(std::size_t n, std::uint64_t seed) {
    std::mt19937_64 rng(seed);
    std::vector<std::pair<std::size_t, std::size_t>> contacts;
    for (std::size_t i = 1; i < n; ++i) contacts.emplace_back(i - 1 - rng() % std::min<std::size_t>(i, 2), i);
    for (std::size_t k = 0; k < n / 6; ++k) {
        const std::size_t a = rng() % (n - 3);
        contacts.emplace_back(a, a + 2 + rng() % 2);
    }
    std::sort(contacts.begin(), contacts.end());
    contacts.erase(std::unique(contacts.begin(), contacts.end()), contacts.end());
    static const char* axes[] = {"+x", "-x", "+y", "-y", "+z", "-z"};
    std::string blocking;
    for (std::size_t k = 0; k < 2 * n; ++k) {
        const std::size_t a = rng() % n, b = rng() % n, d = rng() % 6, d2 = (d + 1 + rng() % 5) % 6;
        if (a != b)
            blocking += fmt::format(R"({}{{"part": "p{}", "by": "p{}", "directions": ["{}", "{}"]}})", blocking.empty() ? "" : ", ", a,
                                    b, axes[d], axes[d2]);
    }
    return testing::contact_product(n, contacts, ", \"blocking\": [" + blocking + "]");
}

// Past 20 parts the nodes are in sharded hash tables that threads look up without a lock while
// others insert and outgrow them: products of 21 to 40 parts with up to 138,000 nodes, some
// without a plan, against the one-thread pass (graph_counter.cpp, which shares no node table
// with the parallel one) on 2 to 4 threads, dead ends and all.
TEST(Threads, ShardedTablesAgreeWithTheOneThreadPass) {
    std::vector<std::string> texts;
    std::vector<std::pair<std::size_t, std::size_t>> ladder;  // 2 x 12 parts: 137,876 nodes
    for (std::size_t c = 0; c < 12; ++c) {
        if (c + 1 < 12) {
            ladder.emplace_back(c, c + 1);
            ladder.emplace_back(12 + c, 12 + c + 1);
        }
        ladder.emplace_back(c, 12 + c);
    }
    texts.push_back(testing::contact_product(24, ladder));
    for (std::uint64_t seed = 0; seed < testing::scaled(20); ++seed) texts.push_back(narrow_product(21 + seed % 20, seed));
    std::size_t large = 0, without_plan = 0;
    for (const std::string& text : texts) {
        Loaded p(text);
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            SCOPED_TRACE(::testing::Message() << to_string(mode) << "\n" << text);
            const GraphCounts one = counted(p.feasibility, mode, 1);
            large += one.nodes > 5000 ? 1 : 0;
            without_plan += one.trees == 0 ? 1 : 0;
            for (std::size_t threads : {2, 3, 4}) {
                SCOPED_TRACE(threads);
                const GraphCounts c = counted(p.feasibility, mode, threads);
                EXPECT_EQ(c.nodes, one.nodes);
                EXPECT_EQ(c.hyperarcs, one.hyperarcs);
                EXPECT_EQ(c.trees, one.trees);
                EXPECT_EQ(c.sequences, one.sequences);
                EXPECT_EQ(c.dead_ends, one.dead_ends);
            }
            if (::testing::Test::HasFailure()) return;
        }
    }
    EXPECT_GT(large, texts.size() / 4);  // threads meet in the tables
    EXPECT_GT(without_plan, 0u);
}

// The team the parallel passes run on: every job runs once on each thread, the calling thread
// being thread 0, on the same threads job after job; a job's exception, on any thread, comes
// back from run() once all have returned, and the team runs the next job as before.
TEST(Threads, ATeamRunsEachJobOnceOnEveryThread) {
    for (std::size_t threads : {1, 2, 3, 4}) {
        SCOPED_TRACE(threads);
        detail::ThreadTeam team(threads);
        ASSERT_EQ(team.threads(), threads);
        const std::thread::id caller = std::this_thread::get_id();
        std::vector<std::thread::id> first(threads);
        for (int job = 0; job < 200; ++job) {
            std::vector<std::atomic<int>> runs(threads);
            std::vector<std::thread::id> ids(threads);
            team.run([&](std::size_t t) {
                runs.at(t).fetch_add(1);
                ids.at(t) = std::this_thread::get_id();
            });
            for (std::size_t t = 0; t < threads; ++t) {
                EXPECT_EQ(runs[t].load(), 1) << "thread " << t << ", job " << job;
                if (job == 0) first[t] = ids[t];
                EXPECT_EQ(ids[t], first[t]) << "thread " << t << " changed at job " << job;
            }
            EXPECT_EQ(ids[0], caller);
            if (job % 50 == 49) {
                for (std::size_t thrower = 0; thrower < threads; ++thrower) {
                    std::atomic<int> returned{0};
                    EXPECT_THROW(team.run([&](std::size_t t) {
                        if (t == thrower) throw std::runtime_error("thrown");
                        returned.fetch_add(1);
                    }),
                                 std::runtime_error);
                    EXPECT_EQ(returned.load(), static_cast<int>(threads) - 1);  // the others ran to the end first
                }
            }
        }
    }
}

TEST(Threads, LimitsStopAParallelCount) {
    // The complete 12-part product: 4,095 nodes. Up to 20 parts the dense pass counts, beyond
    // the depth-first ones (chain 70, 2,485 nodes).
    for (const std::string& text : {testing::complete_product(12), testing::chain_product(70)}) {
        Loaded p(text);
        const std::size_t nodes = count_full_graph(p.feasibility, Mode::assembly).nodes;
        for (std::size_t threads : {1, 2, 3}) {
            SCOPED_TRACE(::testing::Message() << p.model.part_count() << " parts, " << threads << " threads");
            GraphSettings settings;
            settings.threads = threads;
            settings.max_nodes = 100;
            p.feasibility.set_graph_settings(settings);
            try {
                (void)count_full_graph(p.feasibility, Mode::assembly);
                ADD_FAILURE() << "the node limit did not stop the count";
            } catch (const LimitExceeded& e) {
                EXPECT_EQ(e.kind(), LimitExceeded::Kind::nodes);
                EXPECT_EQ(e.nodes(), 100u);
                EXPECT_NE(std::string(e.what()).find("the node limit (100) was reached after 100 nodes"), std::string::npos)
                    << e.what();
            }
            settings.max_nodes = nodes;  // as many as the graph has: within the limit
            p.feasibility.set_graph_settings(settings);
            EXPECT_EQ(count_full_graph(p.feasibility, Mode::assembly).nodes, nodes);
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
    }
}

}  // namespace
}  // namespace aoplan
