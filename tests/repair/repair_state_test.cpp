// Replanning from where the work stands: the state file, and what the plans do after a step,
// a seized bolt, a lost tool, a failed task.

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/io/json_writer.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/io/state_loader.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/repair_state.hpp"
#include "reference/random_model.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

Model satellite() { return load_model(testing::examples_dir() + "/satellite.json"); }

std::vector<std::string> all_plans(ReplacePart& r, const Model& m) {
    std::vector<std::string> out;
    while (auto p = r.next_plan()) out.push_back(to_json(m, *p).dump());
    return out;
}

TEST(RepairState, ParsesAndRefusesBadStates) {
    const Model m = satellite();
    const RepairState s = parse_state(R"({"faulty": ["M"], "bench": [["P", "A"], ["F", "M", "B"]],
        "seized": ["bolts-M"], "lost_tools": ["hex-4"], "replaced": false,
        "failed": [{"split": [["B"], ["F", "M"]], "mode": "disassembly"}]})",
                                      "s.json", m);
    EXPECT_EQ(m.label(s.faulty), "M");
    ASSERT_EQ(s.bench.size(), 2u);
    ASSERT_EQ(s.seized.size(), 1u);
    EXPECT_EQ(m.attachments[s.seized[0]].id, "bolts-M");
    ASSERT_EQ(s.failed.size(), 1u);
    auto refused = [&](const char* text, const char* place, const char* words) {
        try {
            (void)parse_state(text, "s.json", m);
            ADD_FAILURE() << text;
        } catch (const InputError& e) {
            EXPECT_EQ(e.place(), place) << e.what();
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
        }
    };
    refused(R"({"bench": [["F", "P", "M", "A", "B"]]})", "/", "missing \"faulty\"");
    refused(R"({"faulty": ["Q"]})", "/faulty/0", "unknown part");
    refused(R"({"faulty": ["M"], "bench": [["P", "A"], ["F", "M"]]})", "/bench", "does not hold parts B");
    refused(R"({"faulty": ["M"], "bench": [["P", "A", "M"], ["F", "M", "B"]]})", "/bench/1", "two pieces");
    refused(R"({"faulty": ["M"], "seized": ["rivet"]})", "/seized/0", "unknown attachment");
    refused(R"({"faulty": ["M"], "failed": [{"split": [["M"], ["M"]]}]})", "/failed/0/split", "disjoint");
    refused(R"({"faulty": ["M"], "mood": "calm"})", "/mood", "unknown key");
    EXPECT_THROW((void)resources_now(std::nullopt, parse_state(R"({"faulty": ["M"], "lost_tools": ["x"]})", "s.json", m)),
                 InputError);
}

// From the untouched product, replanning is replace: the same counts and the same plans in the
// same order.
TEST(RepairState, FromTheStartIsReplace) {
    std::vector<std::string> models = {testing::four_part_product(), testing::complete_product(4)};
    reference::RandomModelOptions small;
    small.max_parts = 6;
    for (std::uint64_t seed = 0; seed < 40; ++seed) models.push_back(reference::random_model_json(seed, small));
    for (const std::string& text : models) {
        const testing::Loaded p(text);
        for (PartIndex part = 0; part < p.model.part_count(); ++part) {
            const RepairState state = parse_state(R"({"faulty": [")" + p.model.parts[part].id + R"("]})", "s.json", p.model);
            const Model now = model_now(p.model, state);
            Feasibility f(now, resources_now(p.model.resources, state));
            forbid_failed(f, state);
            ReplacePart replan(f, request_from(state, {}, false));
            ReplacePart replace(p.feasibility, repair_of(PartSet::single(part), false));
            const RepairCounts a = replan.count(), b = replace.count();
            ASSERT_EQ(a.plans, b.plans) << text;
            ASSERT_EQ(a.sequences, b.sequences);
            ASSERT_EQ(a.disassembly_trees, b.disassembly_trees);
            if (a.plans <= 2000) {
                ASSERT_EQ(all_plans(replan, now), all_plans(replace, p.model));
            }
        }
    }
}

// Walk the best plan step by step: after each task (and after the replacement) the best plan
// from there costs what the original best plan has left.
// Returns the number of steps checked.
std::size_t walk_best_plan(const Model& model, PartIndex faulty) {
    const Feasibility f(model, model.resources);
    const CostModel costs(f);
    ReplacePart repair(f, repair_of(PartSet::single(faulty), false));
    RepairRanker ranker(repair, costs, Criterion::time);
    const auto best = ranker.next();
    if (!best) return 0;
    const double total = best->cost.total;
    std::vector<PartSet> bench{model.all_parts()};
    double done = 0;
    auto remaining = [&](bool replaced) {
        RepairRequest request = repair_of(PartSet::single(faulty));
        request.bench = bench;
        request.replaced = replaced;
        ReplacePart from_here(f, request);
        RepairRanker r(from_here, costs, Criterion::time);
        auto p = r.next();
        EXPECT_TRUE(p);
        return p ? p->cost.total : -1;
    };
    auto apply = [&](const TaskStep& t, bool split) {
        if (split) {
            bench.erase(std::find(bench.begin(), bench.end(), t.node));
            bench.push_back(t.details.moving);
            bench.push_back(t.details.fixed);
        } else {
            bench.erase(std::find(bench.begin(), bench.end(), t.details.moving));
            bench.erase(std::find(bench.begin(), bench.end(), t.details.fixed));
            bench.push_back(t.node);
        }
        done += costs.task_time(t.details.moving, t.details.fixed, t.details.mode);
    };
    for (const TaskStep& t : best->plan.disassembly) {
        apply(t, true);
        EXPECT_DOUBLE_EQ(remaining(false), total - done) << model.label(t.node);
    }
    for (const Replacement& r : best->plan.replacements) {
        done += costs.replacement_cost(r, Criterion::time);
        if (r.kind == ReplacementKind::rebuilt_from_spares) {
            bench.erase(std::find(bench.begin(), bench.end(), r.piece));
            r.piece.for_each([&](PartIndex i) { bench.push_back(PartSet::single(i)); });
        }
    }
    EXPECT_DOUBLE_EQ(remaining(true), total - done);
    for (const TaskStep& t : best->plan.reassembly) {
        apply(t, false);
        EXPECT_DOUBLE_EQ(remaining(true), total - done) << model.label(t.node);
    }
    EXPECT_DOUBLE_EQ(done, total);
    return best->plan.disassembly.size() + best->plan.reassembly.size() + 1;
}

TEST(RepairState, AfterEachStepTheRestCostsWhatIsLeft) {
    const Model m = satellite();
    EXPECT_EQ(walk_best_plan(m, *m.find_part("M")), 5u);
    EXPECT_EQ(walk_best_plan(m, *m.find_part("B")), 5u);
    std::size_t steps = 0;
    reference::RandomModelOptions o;
    o.max_parts = 6;
    o.costs = true;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        const Model r = parse_model(reference::random_model_json(seed, o), "random.json");
        SCOPED_TRACE(seed);
        for (PartIndex part = 0; part < r.part_count(); ++part) steps += walk_best_plan(r, part);
    }
    EXPECT_GT(steps, 300u);
}

// a, b, c all touching; a is screwed to b and to c. The quickest repair of a takes it off b and
// c at once; with the a-b screw seized, a can only leave with b (both spared, --modules), and
// the pair is rebuilt from spares.
TEST(RepairState, ASeizedBoltForcesAnotherDisassembly) {
    const testing::Loaded p(R"({
      "parts": [{"id": "a"}, {"id": "b"}, {"id": "c"}],
      "contacts": [{"parts": ["a", "b"]}, {"parts": ["a", "c"]}, {"parts": ["b", "c"]}],
      "attachments": [{"id": "ab", "parts": ["a", "b"]}, {"id": "ac", "parts": ["a", "c"]}],
      "spares": ["a", "b"]})");
    const CostModel costs(p.feasibility);
    ReplacePart before(p.feasibility, repair_of(PartSet::single(0), true));
    const auto usual = RepairRanker(before, costs, Criterion::time).next();
    ASSERT_TRUE(usual);
    EXPECT_EQ(p.model.label(usual->plan.disassembly.at(0).details.moving), "a");

    const RepairState state = parse_state(R"({"faulty": ["a"], "seized": ["ab"]})", "s.json", p.model);
    const Model now = model_now(p.model, state);
    const Feasibility f(now, std::nullopt);
    ReplacePart after(f, request_from(state, {}, true));
    const auto forced = RepairRanker(after, costs, Criterion::time).next();
    ASSERT_TRUE(forced);
    ASSERT_EQ(forced->plan.replacements.size(), 1u);
    EXPECT_EQ(now.label(forced->plan.replacements[0].piece), "a b");
    EXPECT_EQ(forced->plan.replacements[0].kind, ReplacementKind::rebuilt_from_spares);
    // Without modules nothing frees a, and the reason names the bolt.
    ReplacePart stuck(f, request_from(state, {}, false));
    EXPECT_EQ(stuck.count().plans, 0);
    const std::string why = stuck.why_no_plan();
    EXPECT_NE(why.find("ab, which is seized"), std::string::npos) << why;
}

TEST(RepairState, LostToolsAndFailedTasks) {
    const Model m = satellite();
    // With the latch tool lost, B can no longer come out: only the plan that lifts M from F+B is left.
    const RepairState lost = parse_state(R"({"faulty": ["M"], "lost_tools": ["latch-tool"]})", "s.json", m);
    const Model lost_now = model_now(m, lost);  // Feasibility keeps a reference to its model
    const Feasibility f(lost_now, resources_now(m.resources, lost));
    ReplacePart r(f, request_from(lost, {}, false));
    EXPECT_EQ(r.count().plans, 1);
    // The direct lift of M failed: the two plans through B remain.
    const RepairState failed = parse_state(
        R"({"faulty": ["M"], "bench": [["P", "A"], ["F", "M", "B"]],
            "failed": [{"split": [["M"], ["F", "B"]], "mode": "disassembly"}]})",
        "s.json", m);
    const Model failed_now = model_now(m, failed);
    Feasibility g(failed_now, resources_now(m.resources, failed));
    forbid_failed(g, failed);
    ReplacePart rest(g, request_from(failed, {}, false));
    const RepairCounts c = rest.count();
    EXPECT_EQ(c.disassembly_trees, 1);
    EXPECT_EQ(c.plans, 2);
}

}  // namespace
}  // namespace aoplan
