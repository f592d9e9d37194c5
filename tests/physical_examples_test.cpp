// The examples written for DESIGN §11 (examples/flashlight.json, examples/laptop.json): every
// plan `replace` lists for each spared part is replayed step by step on the bench, checked with
// the brute-force reference's own rules rather than the engine's: the fixture never moves,
// every piece that exists after a task stands (reference::stable tries every base and every
// subset), no attachment is released or made while a part covering it is on the node, each
// task splits or joins pieces that are on the bench, and the product is whole at the end.

#include <algorithm>
#include <set>

#include <gtest/gtest-spi.h>
#include <gtest/gtest.h>

#include "aoplan/io/model_loader.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "reference/brute_force.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

namespace ref = reference;

bool crosses(const Attachment& a, ref::Mask x, ref::Mask y) {
    bool in_x = false, in_y = false;
    for (PartIndex p : a.parts) {
        in_x = in_x || (x >> p & 1) != 0;
        in_y = in_y || (y >> p & 1) != 0;
    }
    return in_x && in_y;
}

// Checks one task on the bench; `made` is the node split (disassembly) or made (assembly).
void check_task(const Model& m, const TaskStep& step, std::multiset<ref::Mask>& bench, std::size_t number) {
    SCOPED_TRACE(::testing::Message() << "task " << number << ": {" << m.label(step.details.moving) << "} and {"
                                      << m.label(step.details.fixed) << "}");
    const ref::Mask moving = ref::to_mask(step.details.moving), fixed = ref::to_mask(step.details.fixed);
    const ref::Mask node = moving | fixed;
    EXPECT_EQ(node, ref::to_mask(step.node));
    if (m.fixture) {
        EXPECT_EQ(moving >> *m.fixture & 1, 0u) << "the fixture moves";
    }
    for (const Attachment& a : m.attachments)
        if (crosses(a, moving, fixed)) {
            EXPECT_EQ(ref::to_mask(a.covered_by) & node, 0u) << a.id << " is worked on under its cover";
        }
    auto take = [&](ref::Mask piece) {
        auto it = bench.find(piece);
        ASSERT_NE(it, bench.end()) << "{" << ref::mask_label(m, piece) << "} is not on the bench";
        bench.erase(it);
    };
    if (step.details.mode == Mode::disassembly) {
        take(node);
        bench.insert(moving);
        bench.insert(fixed);
    } else {
        take(moving);
        take(fixed);
        bench.insert(node);
    }
    for (ref::Mask piece : bench)
        if (piece != ref::whole_product(m)) {
            EXPECT_TRUE(ref::stable(m, piece)) << "{" << ref::mask_label(m, piece) << "} falls apart";
        }
}

void replay(const Model& m, const RepairPlan& plan) {
    std::multiset<ref::Mask> bench{ref::whole_product(m)};
    std::size_t number = 0;
    for (const TaskStep& s : plan.disassembly) check_task(m, s, bench, ++number);
    for (const Replacement& r : plan.replacements) {
        const ref::Mask piece = ref::to_mask(r.piece);
        ASSERT_EQ(bench.count(piece), 1u);
        if (r.kind == ReplacementKind::rebuilt_from_spares) {
            bench.erase(piece);
            for (PartIndex p : r.piece.indices()) bench.insert(ref::part_bit(p));
        }
    }
    for (const TaskStep& s : plan.reassembly) check_task(m, s, bench, ++number);
    EXPECT_EQ(bench, std::multiset<ref::Mask>{ref::whole_product(m)});
}

void replay_every_plan(const std::string& file, std::size_t at_least) {
    const Model m = load_model(testing::examples_dir() + "/" + file);
    ASSERT_TRUE(m.gravity.has_value());
    ASSERT_TRUE(m.unstable.empty());  // the set-up alone must make the plans physical
    const Feasibility f(m, m.resources);
    std::size_t replayed = 0;
    m.spares.for_each([&](PartIndex part) {
        for (bool modules : {false, true}) {
            ReplacePart repair(f, repair_of(PartSet::single(part), modules));
            while (auto plan = repair.next_plan()) {
                SCOPED_TRACE(::testing::Message() << file << ": replace " << m.parts[part].id << " plan " << replayed);
                replay(m, *plan);
                ++replayed;
                if (::testing::Test::HasFailure()) return;
            }
        }
    });
    EXPECT_GE(replayed, at_least);
}

TEST(PhysicalExamples, EveryFlashlightPlanCanBeCarriedOut) { replay_every_plan("flashlight.json", 100); }

TEST(PhysicalExamples, EveryLaptopPlanCanBeCarriedOut) { replay_every_plan("laptop.json", 500); }

// The replay itself must catch a bad plan: the flashlight's stack lifted by the body.
TEST(PhysicalExamples, TheReplayCatchesAMovingFixture) {
    const Model m = load_model(testing::examples_dir() + "/flashlight.json");
    const Feasibility f(m, m.resources);
    ReplacePart repair(f, repair_of(PartSet::single(*m.find_part("bat2"))));
    auto plan = repair.next_plan();
    ASSERT_TRUE(plan.has_value());
    ASSERT_FALSE(plan->disassembly.empty());
    std::swap(plan->disassembly[0].details.moving, plan->disassembly[0].details.fixed);
    ::testing::TestPartResultArray failures;
    {
        ::testing::ScopedFakeTestPartResultReporter reporter(::testing::ScopedFakeTestPartResultReporter::INTERCEPT_ONLY_CURRENT_THREAD, &failures);
        replay(m, *plan);
    }
    EXPECT_GT(failures.size(), 0);
}

}  // namespace
}  // namespace aoplan
