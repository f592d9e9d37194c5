// The schedule of a plan (cost_model.hpp): when each task starts and ends with independent
// subassemblies worked on at once, and on which lane. Worked out by hand on the examples, and
// held to its definition on every plan of random products: each task starts when what it
// needs is ready (no earlier, no later), tasks of a lane never overlap, and there are exactly as
// many lanes as tasks ever run at once.

#include <algorithm>
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "aoplan/io/model_loader.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "reference/random_model.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

using testing::Loaded;

TEST(Schedule, SatelliteRepairIsOneLane) {
    // The 219 s plan (tests/plans/best_plans_test.cpp): every task waits for the one before it.
    const Model model = load_model(testing::examples_dir() + "/satellite.json");
    const Feasibility f(model, model.resources);
    const CostModel costs(f);
    ReplacePart repair(f, repair_of(PartSet::single(*model.find_part("M")), false));
    std::optional<RepairPlan> plan;
    while ((plan = repair.next_plan()) && plan->disassembly.size() != 2) {
    }
    ASSERT_TRUE(plan);
    const Schedule s = evaluate(*plan, Criterion::makespan, costs).schedule;
    EXPECT_EQ(s.lanes, 1u);
    EXPECT_EQ(s.makespan, 219.0);
    ASSERT_EQ(s.disassembly.size(), 2u);
    EXPECT_EQ(s.disassembly[1].start, 30.0);
    EXPECT_EQ(s.disassembly[1].end, 70.0);
    ASSERT_EQ(s.replacements.size(), 1u);
    EXPECT_EQ(s.replacements[0].end, 130.0);
    ASSERT_EQ(s.reassembly.size(), 2u);
    EXPECT_EQ(s.reassembly[0].end, 182.0);
    EXPECT_EQ(s.reassembly[1].start, 182.0);

    // Counted in tasks, the same plan still takes its seconds on the bench: the breakdown is 4
    // tasks, the schedule the same 219 s (schemas/defs.schema.json: the schedule is in seconds).
    const PlanCost by_tasks = evaluate(*plan, Criterion::tasks, costs);
    EXPECT_EQ(by_tasks.total, 4.0);
    EXPECT_EQ(by_tasks.schedule.makespan, 219.0);
    EXPECT_EQ(by_tasks.critical_path, 219.0);
    EXPECT_EQ(by_tasks.schedule.reassembly[0].end, 182.0);
}

TEST(Schedule, IndependentJoinsRunInParallel) {
    // Four parts in a ring, one second a task: a b and c d joined at once (0-1 s, two lanes),
    // then the two halves (1-2 s). Their times sum to 3 s; the makespan is 2 s.
    const Loaded p(testing::contact_product(4, {{0, 1}, {1, 2}, {2, 3}, {3, 0}}));
    const CostModel costs(p.feasibility);
    const auto pair = [&](std::size_t a, std::size_t b) { return PartSet::single(a) | PartSet::single(b); };
    auto step = [&](const PartSet& moving, const PartSet& fixed) {
        TaskStep t{moving | fixed, p.feasibility.details(moving, fixed, Mode::assembly)};
        return t;
    };
    const AssemblyPlan plan{Mode::assembly,
                            {step(PartSet::single(1), PartSet::single(0)), step(PartSet::single(3), PartSet::single(2)),
                             step(pair(2, 3), pair(0, 1))}};
    const PlanCost cost = evaluate(plan, Criterion::makespan, costs);
    EXPECT_EQ(cost.total, 2.0);
    const Schedule& s = cost.schedule;
    EXPECT_EQ(s.lanes, 2u);
    ASSERT_EQ(s.reassembly.size(), 3u);
    EXPECT_EQ(s.reassembly[0].start, 0.0);
    EXPECT_EQ(s.reassembly[1].start, 0.0);
    EXPECT_NE(s.reassembly[0].lane, s.reassembly[1].lane);
    EXPECT_EQ(s.reassembly[2].start, 1.0);
    EXPECT_EQ(s.reassembly[2].end, 2.0);
}

// Each task's start from its definition: a disassembly task when the task that split off its
// subassembly ends (0 for a root), the first replacement when the whole disassembly ends and
// each next one when the one before ends, a reassembly task when both its inputs are made (the
// start of reassembly for a piece left from the disassembly or replaced).
void expect_definition(const RepairPlan& plan, const PlanCost& cost, std::uint64_t seed) {
    const Schedule& s = cost.schedule;
    ASSERT_EQ(s.disassembly.size(), plan.disassembly.size());
    ASSERT_EQ(s.reassembly.size(), plan.reassembly.size());
    double disassembled = 0;
    for (std::size_t k = 0; k < plan.disassembly.size(); ++k) {
        double expected = 0;
        for (std::size_t j = 0; j < k; ++j) {
            const TaskDetails& d = plan.disassembly[j].details;
            if (d.moving == plan.disassembly[k].node || d.fixed == plan.disassembly[k].node) expected = s.disassembly[j].end;
        }
        EXPECT_EQ(s.disassembly[k].start, expected) << "seed " << seed;
        EXPECT_EQ(s.disassembly[k].end - s.disassembly[k].start, cost.disassembly_times[k]) << "seed " << seed;
        disassembled = std::max(disassembled, s.disassembly[k].end);
    }
    double at = disassembled;
    for (std::size_t k = 0; k < s.replacements.size(); ++k) {
        EXPECT_EQ(s.replacements[k].start, at) << "seed " << seed;
        at = s.replacements[k].end;
    }
    double makespan = at;
    for (std::size_t k = 0; k < plan.reassembly.size(); ++k) {
        double expected = at;
        for (std::size_t j = 0; j < k; ++j) {
            const PartSet& made = plan.reassembly[j].node;
            const TaskDetails& d = plan.reassembly[k].details;
            if (made == d.moving || made == d.fixed) expected = std::max(expected, s.reassembly[j].end);
        }
        EXPECT_EQ(s.reassembly[k].start, expected) << "seed " << seed;
        makespan = std::max(makespan, s.reassembly[k].end);
    }
    EXPECT_EQ(s.makespan, makespan) << "seed " << seed;
    EXPECT_EQ(cost.critical_path, makespan) << "seed " << seed;
    // Lanes: no overlap within one, and as many as the most tasks running at one instant.
    std::vector<ScheduledTask> all;
    for (const auto* part : {&s.disassembly, &s.replacements, &s.reassembly}) all.insert(all.end(), part->begin(), part->end());
    std::size_t most = 0;
    for (const ScheduledTask& t : all) {
        if (t.end == t.start) continue;
        std::size_t running = 0;
        for (const ScheduledTask& u : all) running += u.start <= t.start && t.start < u.end ? 1 : 0;
        most = std::max(most, running);
        for (const ScheduledTask& u : all)
            if (&u != &t && u.lane == t.lane && u.end > u.start) {
                EXPECT_TRUE(u.end <= t.start || t.end <= u.start) << "seed " << seed << ": lane " << t.lane;
            }
    }
    if (most > 0) {
        EXPECT_EQ(s.lanes, most) << "seed " << seed;
    }
}

TEST(Schedule, EveryPlanOfRandomProductsFollowsTheDefinition) {
    reference::RandomModelOptions options;
    options.max_parts = 7;
    options.costs = true;
    std::size_t plans = 0, parallel = 0;
    for (std::uint64_t seed = 0; seed < testing::scaled(400); ++seed) {
        const Loaded l(reference::random_model_json(seed, options));
        const CostModel costs(l.feasibility);
        for (PartIndex faulty = 0; faulty < l.model.part_count(); ++faulty) {
            ReplacePart repair(l.feasibility, repair_of(PartSet::single(faulty), false));
            for (int k = 0; k < 20; ++k) {
                const auto plan = repair.next_plan();
                if (!plan) break;
                const PlanCost cost = evaluate(*plan, Criterion::makespan, costs);
                expect_definition(*plan, cost, seed);
                ++plans;
                parallel += cost.schedule.lanes > 1 ? 1 : 0;
            }
        }
    }
    EXPECT_GT(plans, testing::scaled(400) * 5);
    EXPECT_GT(parallel, plans / 20);  // lanes were put to the test
}

}  // namespace
}  // namespace aoplan
