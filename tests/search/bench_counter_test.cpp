// BenchCounter (src/search/bench_counter.cpp), which counts the reassembly of many benches of
// one product keeping the task lists of the sets of parts it meets, held against
// count_pieces_graph (the depth-first pass over the bench's pieces it replaced in ReplacePart):
// nodes, hyperarcs, trees and sequences of every bench, one counter for many benches of a
// product in a row (random partitions into connected pieces, some met twice), on random
// products with blocking, attachments, covers, annotations, unstable sets and gravity, with
// each split generator; on chains against the closed forms past 2^64 and past max_pieces; on
// complete products whose nodes have too many splits to keep (the bench goes to
// count_pieces_graph); under the node limit; and under a memory limit, which what is kept
// stays within.

#include <algorithm>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/feasibility/pieces.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "reference/random_model.hpp"
#include "support/closed_forms.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

namespace ref = aoplan::reference;
using testing::Loaded;

ref::RandomModelOptions options_of(std::uint64_t seed) {
    ref::RandomModelOptions o;
    switch (seed % 5) {
        case 0:
            o.min_parts = 4;
            o.max_parts = 9;
            break;
        case 1:  // gravity and covers: the rules that look at a side's parts
            o.min_parts = 5;
            o.max_parts = 10;
            o.gravity_probability = 0.7;
            o.cover_probability = 0.6;
            break;
        case 2:  // sparse and larger, as the repair benchmarks are
            o.min_parts = 10;
            o.max_parts = 15;
            o.extra_contact_probability = 0.08;
            o.max_task_annotations = 0;
            o.max_unstable = 0;
            o.max_attachments = 5;
            break;
        case 3:  // every part touches every other
            o.min_parts = 5;
            o.max_parts = 9;
            o.extra_contact_probability = 1;
            o.disconnect_probability = 0;
            break;
        default:
            o.min_parts = 8;
            o.max_parts = 12;
            o.extra_contact_probability = 0.2;
            o.cover_probability = 0.5;
            break;
    }
    return o;
}

// A random partition into connected pieces: single parts, then pieces that touch merged.
std::vector<PartSet> random_pieces(const Feasibility& f, std::mt19937_64& rng) {
    const std::size_t n = f.part_count();
    std::vector<std::size_t> piece(n);
    for (std::size_t i = 0; i < n; ++i) piece[i] = i;
    const std::size_t merges = rng() % (n + 1);
    for (std::size_t k = 0; k < merges; ++k) {
        const PartIndex a = rng() % n;
        const std::vector<PartIndex> near = f.neighbors(a).indices();
        if (near.empty()) continue;
        const std::size_t from = piece[near[rng() % near.size()]], to = piece[a];
        for (std::size_t& p : piece)
            if (p == from) p = to;
    }
    std::vector<PartSet> out;
    for (std::size_t p = 0; p < n; ++p) {
        PartSet s;
        for (std::size_t i = 0; i < n; ++i)
            if (piece[i] == p) s.insert(i);
        if (!s.empty()) out.push_back(s);
    }
    return out;
}

void expect_same(const GraphCounts& got, const GraphCounts& expected) {
    EXPECT_EQ(got.nodes, expected.nodes);
    EXPECT_EQ(got.hyperarcs, expected.hyperarcs);
    EXPECT_EQ(got.trees, expected.trees);
    EXPECT_EQ(got.sequences, expected.sequences);
    EXPECT_TRUE(got.dead_ends.empty());
}

TEST(BenchCounting, AgreesWithTheDepthFirstPassBenchAfterBench) {
    std::size_t benches = 0, with_plans = 0, several_pieces = 0;
    const std::uint64_t seeds = testing::scaled(200);
    for (std::uint64_t seed = 0; seed < seeds; ++seed) {
        const std::string text = ref::random_model_json(seed, options_of(seed));
        Loaded p(text);
        std::mt19937_64 rng(seed);
        const SplitGenerator g = seed % 7 == 0 ? SplitGenerator::naive : seed % 7 == 1 ? SplitGenerator::connected : SplitGenerator::fast;
        GraphSettings settings;
        settings.generator = g;
        p.feasibility.set_graph_settings(settings);
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " " << to_string(mode) << "\n" << text);
            BenchCounter counter(p.feasibility, mode);
            std::vector<std::vector<PartSet>> met;
            for (std::size_t bench = 0; bench < 12; ++bench) {
                // Now and then a bench met before: its nodes' tasks are all kept by then.
                std::vector<PartSet> pieces = !met.empty() && rng() % 4 == 0 ? met[rng() % met.size()] : random_pieces(p.feasibility, rng);
                met.push_back(pieces);
                const bool connected = std::all_of(pieces.begin(), pieces.end(), [&](const PartSet& s) {
                    return s.size() == 1 || p.feasibility.connected(s);
                });
                ASSERT_TRUE(connected);
                const Pieces bench_pieces(p.model.part_count(), pieces);
                const GraphCounts expected = count_pieces_graph(p.feasibility, mode, bench_pieces);
                expect_same(counter.count(bench_pieces), expected);
                ++benches;
                with_plans += expected.trees > 0 ? 1 : 0;
                several_pieces += pieces.size() > 3 ? 1 : 0;
            }
            if (::testing::Test::HasFailure()) return;
        }
    }
    EXPECT_GT(with_plans, benches / 3);
    EXPECT_GT(several_pieces, benches / 2);
}

TEST(BenchCounting, TheRepairBenchmarksProductBenchAfterBench) {
    // examples/sparse40.json (random_sparse(40, 40) of graph_bench): benches of 10 to 30 pieces,
    // past max_pieces now and then.
    const Model model = load_model(testing::examples_dir() + "/sparse40.json");
    const Feasibility f(model, model.resources);
    std::mt19937_64 rng(40);
    BenchCounter counter(f, Mode::assembly);
    std::size_t beyond = 0;
    for (std::size_t bench = 0; bench < testing::scaled(60); ++bench) {
        std::vector<PartSet> pieces;
        do pieces = random_pieces(f, rng);
        while (pieces.size() < 10 || pieces.size() > 30);
        beyond += pieces.size() > BenchCounter::max_pieces ? 1 : 0;
        SCOPED_TRACE(::testing::Message() << "bench " << bench << ", " << pieces.size() << " pieces");
        const Pieces bench_pieces(model.part_count(), pieces);
        expect_same(counter.count(bench_pieces), count_pieces_graph(f, Mode::assembly, bench_pieces));
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(beyond, 0u);
}

TEST(BenchCounting, WhatIsKeptStaysWithinTheMemoryLimitAndTheCountsDoNotChange) {
    // The benches of sparse40 keep hundreds of kilobytes of sets and tasks; under a memory limit a counter
    // keeps at most half of it shared by the threads, leaves the nodes past that to
    // count_pieces_graph, and gives the same counts.
    const Model model = load_model(testing::examples_dir() + "/sparse40.json");
    Feasibility unlimited(model, model.resources), limited(model, model.resources);
    GraphSettings settings;
    settings.threads = 2;
    settings.memory_limit = std::size_t{256} << 10;
    limited.set_graph_settings(settings);
    const std::size_t budget = BenchCounter::kept_budget(settings);
    EXPECT_EQ(budget, std::size_t{64} << 10);
    EXPECT_EQ(BenchCounter::kept_budget(GraphSettings{}), std::size_t{64} << 20);
    BenchCounter free_counter(unlimited, Mode::assembly), held_counter(limited, Mode::assembly);
    std::mt19937_64 rng(41);
    for (std::size_t bench = 0; bench < 40; ++bench) {
        std::vector<PartSet> pieces;
        do pieces = random_pieces(unlimited, rng);
        while (pieces.size() < 12 || pieces.size() > BenchCounter::max_pieces);
        SCOPED_TRACE(::testing::Message() << "bench " << bench << ", " << pieces.size() << " pieces");
        const Pieces bench_pieces(model.part_count(), pieces);
        const GraphCounts expected = count_pieces_graph(unlimited, Mode::assembly, bench_pieces);
        expect_same(free_counter.count(bench_pieces), expected);
        expect_same(held_counter.count(bench_pieces), expected);
        // A refused node passes the budget by the one task it was refused at, no more.
        ASSERT_LE(held_counter.kept_bytes(), budget + 256);
        if (::testing::Test::HasFailure()) return;
    }
    // Without the limit the same benches keep more than the budget: the limit did the holding.
    EXPECT_GT(free_counter.kept_bytes(), 2 * budget);
}

TEST(BenchCounting, ChainsMatchTheClosedFormsPastSixtyFourBitsAndPastMaxPieces) {
    // A chain of 30 parts cut into k runs is a chain of k pieces: k(k+1)/2 nodes, (k^3 - k)/6
    // hyperarcs, Catalan(k - 1) trees and (k - 1)! sequences (past 2^64 from k = 22). The
    // counts switch from 64 to 128 bits at 16 and 19 pieces, and past 23 go to count_pieces_graph.
    const std::size_t n = 30;
    Loaded p(testing::chain_product(n));
    BenchCounter counter(p.feasibility, Mode::assembly);
    std::mt19937_64 rng(30);
    for (std::size_t k = 1; k <= n; ++k) {
        SCOPED_TRACE(k);
        // k - 1 cuts at random places between neighbouring parts.
        std::vector<bool> cut(n - 1, false);
        for (std::size_t made = 0; made + 1 < k;) {
            const std::size_t at = rng() % (n - 1);
            if (!cut[at]) {
                cut[at] = true;
                ++made;
            }
        }
        std::vector<PartSet> pieces(1);
        for (PartIndex i = 0; i < n; ++i) {
            pieces.back().insert(i);
            if (i + 1 < n && cut[i]) pieces.emplace_back();
        }
        ASSERT_EQ(pieces.size(), k);
        const GraphCounts c = counter.count(Pieces(n, pieces));
        EXPECT_EQ(c.nodes, k * (k + 1) / 2);
        EXPECT_EQ(c.hyperarcs, (k * k * k - k) / 6);
        EXPECT_EQ(c.trees, testing::catalan(k - 1));
        EXPECT_EQ(c.sequences, testing::factorial(k - 1));
    }
}

TEST(BenchCounting, NodesWithTooManySplitsToKeepGoToTheDepthFirstPass) {
    // The complete product of 14 parts: the whole has 2^13 - 1 splits, past what one node may
    // keep; benches of single parts and of fewer pieces still match the closed forms
    // ((2k - 3)!! trees, k! (k - 1)! / 2^(k - 1) sequences for k pieces that all touch).
    const std::size_t n = 14;
    Loaded p(testing::complete_product(n));
    BenchCounter counter(p.feasibility, Mode::assembly);
    for (std::size_t k : {n, std::size_t{9}, std::size_t{4}, n}) {
        SCOPED_TRACE(k);
        std::vector<PartSet> pieces;  // k - 1 single parts and the rest
        for (PartIndex i = 0; i + 1 < k; ++i) pieces.push_back(PartSet::single(i));
        PartSet rest;
        for (PartIndex i = k - 1; i < n; ++i) rest.insert(i);
        pieces.push_back(rest);
        const GraphCounts c = counter.count(Pieces(n, pieces));
        const auto pieces_count = static_cast<long>(k);
        EXPECT_EQ(c.trees, testing::double_factorial(2 * pieces_count - 3));
        EXPECT_EQ(c.sequences, testing::factorial(k) * testing::factorial(k - 1) / testing::power(2, k - 1));
        EXPECT_EQ(Count(c.nodes), testing::power(2, k) - 1);
    }
}

TEST(BenchCounting, TheNodeLimitStopsABenchAndTheNextIsCountedAfresh) {
    Loaded p(testing::chain_product(12));
    GraphSettings settings;
    settings.max_nodes = 20;
    p.feasibility.set_graph_settings(settings);
    BenchCounter counter(p.feasibility, Mode::assembly);
    const Pieces singles = Pieces::singletons(12);  // 78 nodes
    EXPECT_THROW((void)count_pieces_graph(p.feasibility, Mode::assembly, singles), LimitExceeded);
    try {
        (void)counter.count(singles);
        ADD_FAILURE() << "no limit met";
    } catch (const LimitExceeded& e) {
        EXPECT_EQ(e.kind(), LimitExceeded::Kind::nodes);
    }
    // Four runs of three parts: 10 nodes, within the limit.
    std::vector<PartSet> runs(4);
    for (PartIndex i = 0; i < 12; ++i) runs[i / 3].insert(i);
    const Pieces four(12, runs);
    expect_same(counter.count(four), count_pieces_graph(p.feasibility, Mode::assembly, four));
    EXPECT_EQ(counter.count(four).nodes, 10u);
}

}  // namespace
}  // namespace aoplan
