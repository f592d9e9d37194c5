// The dense pass of count_full_graph (src/search/dense_counter.cpp: products of up to 20 parts)
// held against the depth-first pass it replaced there (count_pieces_graph over single parts:
// the same recursion, over a hash table of nodes) and, on the smallest products, against the
// brute-force reference: nodes, hyperarcs, trees, sequences and the dead ends, on 1 to 3
// threads, with every node's tasks stored, none (all found again by the generator) or some.
// Random products with blocking, attachments, annotations, unstable sets, gravity and covers,
// a good share of them without a plan; products whose parts all touch each other (their nodes'
// tasks come from the sub-mask loop), some with nothing else (every split a task).

#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "aoplan/feasibility/pieces.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_model.hpp"
#include "search/dense_counter.hpp"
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
        case 0: break;  // 2 to 7 parts
        case 1:
            o.gravity_probability = 0.7;
            o.cover_probability = 0.4;
            break;
        case 2:  // every part touches every other, blocked here and there
            o.min_parts = 4;
            o.max_parts = 11;
            o.extra_contact_probability = 1;
            o.disconnect_probability = 0;
            break;
        case 3:  // the same with nothing else: every split of every node a task
            o.min_parts = 5;
            o.max_parts = 12;
            o.extra_contact_probability = 1;
            o.disconnect_probability = 0;
            o.free_probability = 0;
            o.max_blocking = 0;
            o.max_attachments = 0;
            o.max_task_annotations = 0;
            o.max_unstable = 0;
            break;
        default:
            o.min_parts = 8;
            o.max_parts = 13;
            o.extra_contact_probability = 0.4;
            o.gravity_probability = 0.3;
            break;
    }
    return o;
}

void expect_same(const GraphCounts& got, const GraphCounts& expected) {
    EXPECT_EQ(got.nodes, expected.nodes);
    EXPECT_EQ(got.hyperarcs, expected.hyperarcs);
    EXPECT_EQ(got.trees, expected.trees);
    EXPECT_EQ(got.sequences, expected.sequences);
    EXPECT_EQ(got.dead_ends, expected.dead_ends);
}

TEST(DenseCounting, AgreesWithTheDepthFirstPassAndTheReference) {
    std::size_t with_plans = 0, without = 0, against_reference = 0;
    const std::uint64_t seeds = testing::scaled(300);
    for (std::uint64_t seed = 0; seed < seeds; ++seed) {
        const std::string text = ref::random_model_json(seed, options_of(seed));
        Loaded p(text);
        const std::size_t n = p.model.part_count();
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " " << to_string(mode) << "\n" << text);
            p.feasibility.set_graph_settings({});
            const GraphCounts depth_first = count_pieces_graph(p.feasibility, mode, Pieces::singletons(n));
            (depth_first.trees > 0 ? with_plans : without) += 1;
            if (n <= 7) {
                const ref::GraphCounts r = ref::full_counts(p.model, mode, p.model.resources);
                EXPECT_EQ(depth_first.nodes, r.nodes);
                EXPECT_EQ(depth_first.hyperarcs, r.hyperarcs);
                EXPECT_EQ(depth_first.trees, r.trees);
                EXPECT_EQ(depth_first.sequences, r.sequences);
                ++against_reference;
            }
            for (std::size_t threads : {1, 2, 3}) {
                SCOPED_TRACE(::testing::Message() << threads << " threads");
                GraphSettings settings;
                settings.threads = threads;
                p.feasibility.set_graph_settings(settings);
                if (threads != 3) expect_same(count_full_graph(p.feasibility, mode), depth_first);  // every task stored
                // None stored, and a few blocks of them (the nodes past those find theirs again).
                if (threads == 2) continue;
                for (std::size_t stored_bytes : {std::size_t{0}, std::size_t{3 * 8192 + 1}}) {
                    SCOPED_TRACE(::testing::Message() << stored_bytes << " bytes of stored tasks");
                    expect_same(detail::count_full_graph_densely(p.feasibility, mode, stored_bytes), depth_first);
                }
            }
            if (::testing::Test::HasFailure()) return;
        }
    }
    EXPECT_GT(with_plans, seeds / 2);
    EXPECT_GT(without, seeds / 5);
    EXPECT_GT(against_reference, seeds / 2);
}

TEST(DenseCounting, TheSplitGeneratorsGiveTheSameCountsAndDeadEnds) {
    // The diagnosis follows the generator's order of the tasks, as the depth-first pass does.
    std::size_t without = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(100); ++seed) {
        const std::string text = ref::random_model_json(seed, options_of(seed));
        Loaded p(text);
        for (SplitGenerator g : {SplitGenerator::naive, SplitGenerator::connected, SplitGenerator::fast}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " generator " << static_cast<int>(g) << "\n" << text);
            GraphSettings settings;
            settings.generator = g;
            settings.threads = 1 + seed % 2;
            p.feasibility.set_graph_settings(settings);
            const GraphCounts dense = count_full_graph(p.feasibility, Mode::disassembly);
            without += dense.trees == 0 ? 1 : 0;
            expect_same(dense, count_pieces_graph(p.feasibility, Mode::disassembly, Pieces::singletons(p.model.part_count())));
        }
        if (::testing::Test::HasFailure()) return;
    }
    EXPECT_GT(without, 0u);
}

}  // namespace
}  // namespace aoplan
