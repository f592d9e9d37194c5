// Tests of the cost reference (tests/reference/cost_reference.hpp) and of the brute-force
// reference's repair of several faulty parts: every criterion of DESIGN §9 on small products
// worked out by hand (the working is in the comments), multi-fault counts worked out by hand,
// and the single-fault functions against the multi-fault ones with one part on random models.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "aoplan/io/model_loader.hpp"
#include "reference/brute_force.hpp"
#include "reference/cost_reference.hpp"
#include "reference/random_model.hpp"

namespace aoplan::reference {
namespace {

const std::optional<Resources> kNoResources;

// --- model text ---------------------------------------------------------------------------

std::string pid(std::size_t i) { return "\"p" + std::to_string(i) + "\""; }

std::string model_json(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& contacts,
                       const std::string& more = "") {
    std::string parts = "[";
    for (std::size_t i = 0; i < n; ++i) parts += std::string(i ? ", " : "") + "{\"id\": " + pid(i) + "}";
    std::string c = "[";
    for (std::size_t k = 0; k < contacts.size(); ++k)
        c += std::string(k ? ", " : "") + "{\"parts\": [" + pid(contacts[k].first) + ", " + pid(contacts[k].second) +
             "]}";
    return "{\"name\": \"t\", \"parts\": " + parts + "], \"contacts\": " + c + "]" + more + "}";
}

Model parse(const std::string& text) { return parse_model(text, "test"); }

std::vector<std::pair<std::size_t, std::size_t>> all_pairs(std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> c;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) c.emplace_back(i, j);
    return c;
}

Model complete(std::size_t n, const std::string& more = "") { return parse(model_json(n, all_pairs(n), more)); }

Model chain(std::size_t n, const std::string& more = "") {
    std::vector<std::pair<std::size_t, std::size_t>> c;
    for (std::size_t i = 0; i + 1 < n; ++i) c.emplace_back(i, i + 1);
    return parse(model_json(n, c, more));
}

DirectionIndex direction(const Model& m, const std::string& name) {
    const std::optional<DirectionIndex> d = m.find_direction(name);
    if (!d) ADD_FAILURE() << "no direction " << name;
    return d.value_or(0);
}

Hyperarc arc(Mask parent, Mask a, Mask b) { return {parent, {std::min(a, b), std::max(a, b)}}; }

std::vector<double> sorted(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v;
}

constexpr Criterion kCriteria[] = {Criterion::tasks, Criterion::time, Criterion::makespan, Criterion::changes};

// --- one task -----------------------------------------------------------------------------

TEST(CostReferenceTask, TimeToolsAndMovingSide) {
    // p0 - p1 - p2; bolt b on p0 p1, glue g on p0 p1 p2; an annotation on {p0} | {p1 p2}.
    const Model m = chain(3, R"(, "attachments": [
        {"id": "b", "type": "bolt", "parts": ["p0", "p1"], "time": {"disassembly": 2, "assembly": 3},
         "requires": {"disassembly": {"tools": ["hex-4"]}, "assembly": {"tools": ["hex-5"]}}},
        {"id": "g", "type": "glue", "parts": ["p0", "p1", "p2"], "time": {"assembly": 7}}],
        "tasks": [{"split": [["p1", "p2"], ["p0"]], "time": {"disassembly": 4},
                   "requires": {"disassembly": {"tools": ["torx-20"]}}}],
        "costs": {"task": {"disassembly": 1, "assembly": 0.5}})");
    const Hyperarc top = arc(0b111, 0b001, 0b110);
    const Hyperarc low = arc(0b110, 0b010, 0b100);
    const Hyperarc other = arc(0b111, 0b011, 0b100);
    // top releases b and g and has the annotation: 1 + 2 + 0 + 4; assembly 0.5 + 3 + 7 + 0.
    EXPECT_EQ(task_time(m, Mode::disassembly, top), 7);
    EXPECT_EQ(task_time(m, Mode::assembly, top), 10.5);
    // {p1 p2} -> p1 + p2: g has p1 and p2 on the two sides (p0 is outside the node): 1 + 0; 0.5 + 7.
    EXPECT_EQ(task_time(m, Mode::disassembly, low), 1);
    EXPECT_EQ(task_time(m, Mode::assembly, low), 7.5);
    // {p0 p1} | p2: only g.
    EXPECT_EQ(task_time(m, Mode::assembly, other), 7.5);
    EXPECT_EQ(task_tools(m, Mode::disassembly, top), (std::set<std::string>{"hex-4", "torx-20"}));
    EXPECT_EQ(task_tools(m, Mode::assembly, top), (std::set<std::string>{"hex-5"}));
    EXPECT_TRUE(task_tools(m, Mode::assembly, low).empty());
    // The smaller side moves; on a tie, the side without the node's lowest part.
    EXPECT_EQ(moving_side(m, top), 0b001U);
    EXPECT_EQ(moving_side(m, other), 0b100U);
    EXPECT_EQ(moving_side(m, low), 0b100U);                      // tie in {p1 p2}: p1 is the lowest
    EXPECT_EQ(moving_side(m, arc(0b1111, 0b0011, 0b1100)), 0b1100U);  // tie: p0 stays
    EXPECT_EQ(moving_side(m, arc(0b1111, 0b0101, 0b1010)), 0b1010U);
    EXPECT_EQ(moving_side(m, arc(0b1100, 0b0100, 0b1000)), 0b1000U);
    // With p2 on the fixture, the other side moves, whatever its size.
    Model fixed = m;
    fixed.fixture = 2;
    EXPECT_EQ(moving_side(fixed, top), 0b001U);
    EXPECT_EQ(moving_side(fixed, arc(0b111, 0b100, 0b011)), 0b011U);
    EXPECT_EQ(moving_side(fixed, arc(0b1111, 0b0101, 0b1010)), 0b1010U);
    EXPECT_EQ(moving_side(fixed, arc(0b1111, 0b0011, 0b1100)), 0b0011U);
    EXPECT_EQ(moving_side(fixed, arc(0b0011, 0b0001, 0b0010)), 0b0010U);  // no fixture in the node: the rule
}

TEST(CostReferenceTask, MovingDirections) {
    // p1 leaves p0 along +z only; p2 is blocked by p1 along +x.
    const Model m = parse(R"({"parts": [{"id": "p0"}, {"id": "p1"}, {"id": "p2"}],
        "contacts": [{"parts": ["p1", "p0"], "free": ["+z"]}, {"parts": ["p1", "p2"]}],
        "blocking": [{"part": "p2", "by": "p1", "directions": ["+x"]}]})");
    const DirectionIndex px = direction(m, "+x");
    const DirectionIndex mx = direction(m, "-x");
    const DirectionIndex pz = direction(m, "+z");
    const DirectionIndex mz = direction(m, "-z");
    // {p0 p1}: p1 moves (tie, p0 is the lowest): +z; in assembly it approaches along -z.
    EXPECT_EQ(moving_directions(m, Mode::disassembly, arc(0b011, 0b001, 0b010)), std::vector<DirectionIndex>{pz});
    EXPECT_EQ(moving_directions(m, Mode::assembly, arc(0b011, 0b001, 0b010)), std::vector<DirectionIndex>{mz});
    // {p1 p2}: p2 moves, every direction but +x.
    std::vector<DirectionIndex> all_but_px;
    for (DirectionIndex d = 0; d < m.directions.size(); ++d)
        if (d != px) all_but_px.push_back(d);
    EXPECT_EQ(moving_directions(m, Mode::disassembly, arc(0b110, 0b010, 0b100)), all_but_px);
    std::vector<DirectionIndex> all_but_mx;
    for (DirectionIndex d = 0; d < m.directions.size(); ++d)
        if (d != mx) all_but_mx.push_back(d);
    EXPECT_EQ(moving_directions(m, Mode::assembly, arc(0b110, 0b010, 0b100)), all_but_mx);
    // p0 | {p1 p2}: p0 moves; p0 leaves p1 only along -z (the negation of p1's free +z).
    EXPECT_EQ(moving_directions(m, Mode::disassembly, arc(0b111, 0b001, 0b110)), std::vector<DirectionIndex>{mz});
}

TEST(CostReferenceTask, LinearOrdersListed) {
    const Tree balanced{{0b1111, {0b0011, 0b1100}}, {0b0011, {0b0001, 0b0010}}, {0b1100, {0b0100, 0b1000}}};
    const Hyperarc top = arc(0b1111, 0b0011, 0b1100);
    const Hyperarc left = arc(0b0011, 0b0001, 0b0010);
    const Hyperarc right = arc(0b1100, 0b0100, 0b1000);
    EXPECT_EQ(all_linear_orders(balanced, Mode::disassembly),
              (std::vector<std::vector<Hyperarc>>{{top, left, right}, {top, right, left}}));
    EXPECT_EQ(all_linear_orders(balanced, Mode::assembly),
              (std::vector<std::vector<Hyperarc>>{{left, right, top}, {right, left, top}}));
    EXPECT_EQ(all_linear_orders(Tree{}, Mode::assembly), std::vector<std::vector<Hyperarc>>(1));
    // The count agrees with the reference's DP on every full tree of the complete product of 5.
    const Model m = complete(5);
    for (Mode mode : {Mode::assembly, Mode::disassembly})
        for (const Tree& t : full_trees(m, mode, kNoResources))
            EXPECT_EQ(mpz_class(static_cast<unsigned long>(all_linear_orders(t, mode).size())), linear_orders(t, mode));
}

// --- each criterion by hand ------------------------------------------------------------------

TEST(CostReferenceCriteria, TasksCountBothPhases) {
    // Complete product of 3, repair of p0 (DESIGN §8: 3 disassembly trees, 7 plans):
    // p0 | {p1 p2} then p0 back on: 1 + 1 tasks; {p0 p1} | p2 then p0 | p1 (or {p0 p2} | p1 then
    // p0 | p2): 2 tasks, and the three single parts reassembled by any of 3 trees of 2 tasks.
    const Model m = complete(3);
    EXPECT_EQ(sorted(all_plan_costs(m, 0, 0, false, kNoResources, Criterion::tasks)),
              (std::vector<double>{2, 4, 4, 4, 4, 4, 4}));
    // Full plans: always n - 1 tasks.
    EXPECT_EQ(all_plan_costs(m, Mode::assembly, kNoResources, Criterion::tasks), (std::vector<double>{2, 2, 2}));
    // Default costs (1 s per task, 0 for the rest): time == tasks.
    EXPECT_EQ(sorted(all_plan_costs(m, 0, 0, false, kNoResources, Criterion::time)),
              (std::vector<double>{2, 4, 4, 4, 4, 4, 4}));
}

TEST(CostReferenceCriteria, TimeOfARepair) {
    // Chain p0 - p1 - p2. Bolt b01 (p0 p1): 2 s off, 3 s on. Bolt b12 (p1 p2): 1 s off, 1 s on.
    // Tasks 1 s in disassembly, 2 s in assembly; replacing costs 5 s; the split p0 | {p1 p2}
    // takes 4 s more in disassembly.
    const Model m = chain(3, R"(, "attachments": [
        {"id": "b01", "type": "bolt", "parts": ["p0", "p1"], "time": {"disassembly": 2, "assembly": 3}},
        {"id": "b12", "type": "bolt", "parts": ["p1", "p2"], "time": {"disassembly": 1, "assembly": 1}}],
        "tasks": [{"split": [["p0"], ["p1", "p2"]], "time": {"disassembly": 4}}],
        "costs": {"task": {"disassembly": 1, "assembly": 2}, "replace": 5})");
    // Repair of p0:
    //  D1: p0 | {p1 p2} (1 + 2 + 4 = 7); replace p0 (5); p0 + {p1 p2} (2 + 3 = 5): 17.
    //  D2: {p0 p1} | p2 (1 + 1 = 2), p0 | p1 (1 + 2 = 3); replace (5); then either
    //      p0 + p1 (2 + 3), {p0 p1} + p2 (2 + 1)  or  p1 + p2 (2 + 1), p0 + {p1 p2} (2 + 3): 5 + 5 + 8 = 18.
    const std::vector<CostedRepairPlan> by_time = costed_repair_plans(m, 0, 0, false, kNoResources, Criterion::time);
    ASSERT_EQ(by_time.size(), 3U);
    EXPECT_EQ(by_time[0].cost, 17);
    EXPECT_EQ(by_time[1].cost, 18);
    EXPECT_EQ(by_time[2].cost, 18);
    EXPECT_EQ(by_time[0].plan.disassembly, (std::vector<std::pair<Mask, Mask>>{{0b111, 0b110}}));
    EXPECT_EQ(by_time[0].plan.reassembly, (Tree{arc(0b111, 0b001, 0b110)}));
    // The tasks criterion prefers the same plan (2 tasks against 4).
    EXPECT_EQ(sorted(all_plan_costs(m, 0, 0, false, kNoResources, Criterion::tasks)), (std::vector<double>{2, 4, 4}));
    // Every tree is a chain here: makespan == time; no change costs: changes == time.
    EXPECT_EQ(sorted(all_plan_costs(m, 0, 0, false, kNoResources, Criterion::makespan)),
              (std::vector<double>{17, 18, 18}));
    EXPECT_EQ(sorted(all_plan_costs(m, 0, 0, false, kNoResources, Criterion::changes)),
              (std::vector<double>{17, 18, 18}));
    // Rebuilt from spares counts one replacement per part: with p1 spared and --modules,
    // {p0 p1} | p2 stops at {p0 p1}, rebuilt: 2 + 2 × 5 + (p0 + p1: 5, then + p2: 3, or p1 + p2:
    // 3, then p0 +: 5) = 20.
    const std::vector<CostedRepairPlan> rebuilt = costed_repair_plans(m, 0, part_bit(1), true, kNoResources, Criterion::time);
    std::vector<double> rebuilt_costs;
    for (const CostedRepairPlan& p : rebuilt)
        if (p.plan.replacement == ReplacementKind::rebuilt) rebuilt_costs.push_back(p.cost);
    EXPECT_EQ(rebuilt_costs, (std::vector<double>{20, 20}));
    for (const CostedRepairPlan& p : rebuilt)
        if (p.plan.replacement == ReplacementKind::rebuilt) {
            EXPECT_EQ(replace_cost(m, p.plan), 10);
        }
}

TEST(CostReferenceCriteria, MakespanPrefersABalancedTreeThatTimeDoesNot) {
    // Chain p0 - p1 - p2 - p3, assembly. Tasks take 2 s; joining {p0 p1} with {p2 p3} takes 1 s more.
    // The 5 trees: four that add one part at a time (3 tasks in a row: time 6, makespan 6) and
    // the balanced one: p0 + p1 (2) and p2 + p3 (2) side by side, then {p0 p1} + {p2 p3} (3):
    // time 7, makespan 2 + 3 = 5.
    const Model m = chain(4, R"(, "tasks": [{"split": [["p0", "p1"], ["p2", "p3"]], "time": {"assembly": 1}}],
        "costs": {"task": {"disassembly": 2, "assembly": 2}})");
    const Tree balanced{arc(0b1111, 0b0011, 0b1100), arc(0b0011, 0b0001, 0b0010), arc(0b1100, 0b0100, 0b1000)};
    EXPECT_EQ(plan_cost(m, balanced, Mode::assembly, Criterion::time), 7);
    EXPECT_EQ(plan_cost(m, balanced, Mode::assembly, Criterion::makespan), 5);
    EXPECT_EQ(plan_cost(m, balanced, Mode::assembly, Criterion::tasks), 3);
    EXPECT_EQ(sorted(all_plan_costs(m, Mode::assembly, kNoResources, Criterion::time)),
              (std::vector<double>{6, 6, 6, 6, 7}));
    EXPECT_EQ(sorted(all_plan_costs(m, Mode::assembly, kNoResources, Criterion::makespan)),
              (std::vector<double>{5, 6, 6, 6, 6}));
    const std::vector<CostedTree> by_time = costed_full_trees(m, Mode::assembly, kNoResources, Criterion::time);
    const std::vector<CostedTree> by_makespan = costed_full_trees(m, Mode::assembly, kNoResources, Criterion::makespan);
    EXPECT_NE(by_time.front().tree, balanced);
    EXPECT_EQ(by_makespan.front().tree, balanced);
    EXPECT_EQ(by_makespan.front().cost, 5);
    // In disassembly the annotation adds nothing: the balanced tree takes 6 s, 4 s of makespan.
    EXPECT_EQ(plan_cost(m, balanced, Mode::disassembly, Criterion::time), 6);
    EXPECT_EQ(plan_cost(m, balanced, Mode::disassembly, Criterion::makespan), 4);
}

TEST(CostReferenceCriteria, MakespanOfARepairWithTwoFaultyParts) {
    // Complete product of 4, p0 and p1 faulty; glue on p0 p2 takes 5 s to undo. Tasks 1 s in
    // disassembly, 2 s in assembly; a replacement 3 s. The plan:
    //   disassembly {p0 p1 p2 p3} -> {p0 p2} + {p1 p3} (1), {p0 p2} -> p0 + p2 (1 + 5 glue),
    //               {p1 p3} -> p1 + p3 (1);
    //   replace p0 and p1 by spare parts (3 + 3);
    //   reassembly p0 + p1 (2), p2 + p3 (2), {p0 p1} + {p2 p3} (2; the glue is made: 0 s).
    // time = 8 + 6 + 6 = 20. makespan = (1 + 6) + 6 + (2 + 2) = 17. tasks 6.
    const Model m = complete(4, R"(, "attachments": [{"id": "g", "type": "glue", "parts": ["p0", "p2"],
        "time": {"disassembly": 5}}], "costs": {"task": {"disassembly": 1, "assembly": 2}, "replace": 3})");
    ReferenceRepairPlan p;
    p.disassembly_tree = {arc(0b1111, 0b0101, 0b1010), arc(0b0101, 0b0001, 0b0100), arc(0b1010, 0b0010, 0b1000)};
    p.replaced_pieces = {{0b0001, ReplacementKind::spare_part}, {0b0010, ReplacementKind::spare_part}};
    p.reassembly = {arc(0b1111, 0b0011, 0b1100), arc(0b0011, 0b0001, 0b0010), arc(0b1100, 0b0100, 0b1000)};
    const std::vector<ReferenceRepairPlan> plans = repair_plans(m, FaultyParts{0b0011}, 0, false, kNoResources);
    ASSERT_NE(std::find(plans.begin(), plans.end(), p), plans.end());
    EXPECT_EQ(plan_cost(m, p, Criterion::time), 20);
    EXPECT_EQ(plan_cost(m, p, Criterion::makespan), 17);
    EXPECT_EQ(plan_cost(m, p, Criterion::tasks), 6);
    EXPECT_EQ(longest_path(m, p.disassembly_tree, Mode::disassembly), 7);
    EXPECT_EQ(longest_path(m, p.reassembly, Mode::assembly), 4);
    EXPECT_EQ(replace_cost(m, p), 6);
}

TEST(CostReferenceCriteria, ChangesPreferAPlanThatTimeDoesNot) {
    // Complete product of 3, assembly. Bolts f0 (p0 p1) and f1 (p1 p2) both need hex-4 to make.
    // Joining {p0 p1} + p2 or {p1 p2} + p0 takes 1 s more. A tool change costs 5 s. No blocking:
    // every task may move along any direction, so directions can always stay the same.
    //   A: p0 + p1 (hex-4, 1 s), {p0 p1} + p2 (f1: hex-4, 2 s): time 3, no tool change: changes 3.
    //   B: p1 + p2 (hex-4, 1 s), p0 + {p1 p2} (f0: hex-4, 2 s): time 3, changes 3.
    //   C: p0 + p2 (no bolt: {}, 1 s), {p0 p2} + p1 (f0 and f1: hex-4, 1 s): time 2, one change: 7.
    const Model m = complete(3, R"(, "attachments": [
        {"id": "f0", "type": "bolt", "parts": ["p0", "p1"], "requires": {"assembly": {"tools": ["hex-4"]}}},
        {"id": "f1", "type": "bolt", "parts": ["p1", "p2"], "requires": {"assembly": {"tools": ["hex-4"]}}}],
        "tasks": [{"split": [["p0", "p1"], ["p2"]], "time": {"assembly": 1}},
                  {"split": [["p1", "p2"], ["p0"]], "time": {"assembly": 1}}],
        "costs": {"tool_change": 5, "direction_change": 7})");
    const Tree a{arc(0b111, 0b011, 0b100), arc(0b011, 0b001, 0b010)};
    const Tree b{arc(0b111, 0b001, 0b110), arc(0b110, 0b010, 0b100)};
    const Tree c{arc(0b111, 0b101, 0b010), arc(0b101, 0b001, 0b100)};
    EXPECT_EQ(plan_cost(m, a, Mode::assembly, Criterion::time), 3);
    EXPECT_EQ(plan_cost(m, b, Mode::assembly, Criterion::time), 3);
    EXPECT_EQ(plan_cost(m, c, Mode::assembly, Criterion::time), 2);
    EXPECT_EQ(plan_cost(m, a, Mode::assembly, Criterion::changes), 3);
    EXPECT_EQ(plan_cost(m, b, Mode::assembly, Criterion::changes), 3);
    EXPECT_EQ(plan_cost(m, c, Mode::assembly, Criterion::changes), 7);
    const std::vector<CostedTree> by_time = costed_full_trees(m, Mode::assembly, kNoResources, Criterion::time);
    const std::vector<CostedTree> by_changes = costed_full_trees(m, Mode::assembly, kNoResources, Criterion::changes);
    ASSERT_EQ(by_time.size(), 3U);
    EXPECT_EQ(by_time.front().tree, c);
    EXPECT_EQ(by_time.front().cost, 2);
    EXPECT_NE(by_changes.front().tree, c);
    EXPECT_EQ(by_changes.front().cost, 3);
    EXPECT_EQ(by_changes.back().tree, c);
    // The empty tool set is a tool set: C's first task needs none, its second hex-4.
    const ChosenSequence s = least_change_sequence(m, c, Mode::assembly);
    EXPECT_EQ(s.penalty, 5);
    ASSERT_EQ(s.steps.size(), 2U);
    EXPECT_EQ(s.directions[0], s.directions[1]);
}

// The four-part stack used for directions: p1 leaves p0 along +x; {p2 p3} leaves {p0 p1}
// along +z (p2 leaves p1 along +z); p3 leaves p2 along `p3_free`. A direction change costs 10 s.
// `p1_free` (a JSON list) replaces p1's +x.
std::string stack(const std::string& p3_free, const std::string& more = "", const std::string& p1_free = R"(["+x"])") {
    return R"({"parts": [{"id": "p0"}, {"id": "p1"}, {"id": "p2"}, {"id": "p3"}],
        "contacts": [{"parts": ["p1", "p0"], "free": )" + p1_free + R"(}, {"parts": ["p2", "p1"], "free": ["+z"]},
                     {"parts": ["p3", "p2"], "free": [")" +
           p3_free + R"("]}], "costs": {"direction_change": 10})" + more + "}";
}

TEST(CostReferenceCriteria, ChangesDependOnTheOrder) {
    // The balanced tree: {p0 p1 p2 p3} -> {p0 p1} + {p2 p3}, then p0 + p1 and p2 + p3. Moving
    // sides (ties: the side without the node's lowest part): {p2 p3} (+z), p1 (+x), p3 (+z).
    // Disassembly orders: top, {p0 p1}, {p2 p3}: +z +x +z, 2 changes; top, {p2 p3}, {p0 p1}:
    // +z +z +x, 1 change. changes = 3 + 10.
    const Model m = parse(stack("+z"));
    const Tree t{arc(0b1111, 0b0011, 0b1100), arc(0b0011, 0b0001, 0b0010), arc(0b1100, 0b0100, 0b1000)};
    const std::vector<Tree> trees = full_trees(m, Mode::disassembly, kNoResources);
    ASSERT_NE(std::find(trees.begin(), trees.end(), t), trees.end());
    const DirectionIndex px = direction(m, "+x");
    const DirectionIndex pz = direction(m, "+z");
    const DirectionIndex mx = direction(m, "-x");
    const DirectionIndex mz = direction(m, "-z");
    EXPECT_EQ(plan_cost(m, t, Mode::disassembly, Criterion::time), 3);
    EXPECT_EQ(plan_cost(m, t, Mode::disassembly, Criterion::changes), 13);
    const ChosenSequence s = least_change_sequence(m, t, Mode::disassembly);
    const Hyperarc top = arc(0b1111, 0b0011, 0b1100);
    const Hyperarc left = arc(0b0011, 0b0001, 0b0010);
    const Hyperarc right = arc(0b1100, 0b0100, 0b1000);
    EXPECT_EQ(s.steps, (std::vector<Step>{{top, Mode::disassembly}, {right, Mode::disassembly}, {left, Mode::disassembly}}));
    EXPECT_EQ(s.directions, (std::vector<std::optional<DirectionIndex>>{pz, pz, px}));
    EXPECT_EQ(s.penalty, 10);
    EXPECT_EQ(change_penalty(m, {{top, Mode::disassembly}, {left, Mode::disassembly}, {right, Mode::disassembly}},
                             {pz, px, pz}),
              20);
    EXPECT_THROW((void)change_penalty(m, {{top, Mode::disassembly}}, {px}), std::invalid_argument);
    // Assembly: -x (p1 approaches), -z, -z in the order {p0 p1}, {p2 p3}, top: 1 change.
    EXPECT_EQ(plan_cost(m, t, Mode::assembly, Criterion::changes), 13);
    const ChosenSequence a = least_change_sequence(m, t, Mode::assembly);
    EXPECT_EQ(a.directions, (std::vector<std::optional<DirectionIndex>>{mx, mz, mz}));
    EXPECT_EQ(a.steps.back().task, top);
}

TEST(CostReferenceCriteria, ATaskWithoutDirectionNeverCountsAChange) {
    // p3 leaves p2 along +y. With p1 free along +x: +z +x +y or +z +y +x, 2 changes either way.
    const Tree t{arc(0b1111, 0b0011, 0b1100), arc(0b0011, 0b0001, 0b0010), arc(0b1100, 0b0100, 0b1000)};
    EXPECT_EQ(plan_cost(parse(stack("+y")), t, Mode::disassembly, Criterion::changes), 3 + 20);
    // Now p1 may not leave p0 along any direction, and p0 | p1 is declared feasible: that task
    // has no direction. Order top, {p0 p1}, {p2 p3}: +z, none, +y: no change is counted.
    const Model m = parse(stack("+y", R"(, "tasks": [{"split": [["p0"], ["p1"]], "feasible": true}])", "[]"));
    const Hyperarc left = arc(0b0011, 0b0001, 0b0010);
    EXPECT_TRUE(moving_directions(m, Mode::disassembly, left).empty());
    EXPECT_TRUE(moving_directions(m, Mode::assembly, left).empty());
    EXPECT_EQ(plan_cost(m, t, Mode::disassembly, Criterion::changes), 3);
    const ChosenSequence s = least_change_sequence(m, t, Mode::disassembly);
    EXPECT_EQ(s.steps[1].task, left);
    EXPECT_FALSE(s.directions[1].has_value());
    // The other order, +z +y none, counts the one change between the first two.
    const Hyperarc top = arc(0b1111, 0b0011, 0b1100);
    const Hyperarc right = arc(0b1100, 0b0100, 0b1000);
    EXPECT_EQ(change_penalty(m, {{top, Mode::disassembly}, {right, Mode::disassembly}, {left, Mode::disassembly}},
                             {direction(m, "+z"), direction(m, "+y"), std::nullopt}),
              10);
}

TEST(CostReferenceCriteria, ChangesAcrossTheReplacement) {
    // Two parts: p1 leaves p0 along +z. The bolt needs hex-4 to undo (1 s) and hex-5 to do up
    // (2 s). Tasks 1 s, replacement 2 s, tool change 3 s, direction change 4 s. Repair of p0:
    // p0 | p1 (+z, hex-4, 2 s), replace (2 s), p0 + p1 (-z, hex-5, 3 s). The last disassembly
    // task and the first reassembly task are consecutive: one tool change, one direction change.
    const Model m = parse(R"({"parts": [{"id": "p0"}, {"id": "p1"}],
        "contacts": [{"parts": ["p1", "p0"], "free": ["+z"]}],
        "attachments": [{"id": "b", "type": "bolt", "parts": ["p0", "p1"], "time": {"disassembly": 1, "assembly": 2},
                         "requires": {"disassembly": {"tools": ["hex-4"]}, "assembly": {"tools": ["hex-5"]}}}],
        "costs": {"task": {"disassembly": 1, "assembly": 1}, "replace": 2, "tool_change": 3, "direction_change": 4}})");
    for (PartIndex f : {PartIndex{0}, PartIndex{1}}) {
        const std::vector<ReferenceRepairPlan> plans = repair_plans(m, f, 0, false, kNoResources);
        ASSERT_EQ(plans.size(), 1U);
        EXPECT_EQ(plan_cost(m, plans[0], Criterion::tasks), 2);
        EXPECT_EQ(plan_cost(m, plans[0], Criterion::time), 7);
        EXPECT_EQ(plan_cost(m, plans[0], Criterion::makespan), 7);
        EXPECT_EQ(plan_cost(m, plans[0], Criterion::changes), 14);
        const ChosenSequence s = least_change_sequence(m, plans[0]);
        ASSERT_EQ(s.steps.size(), 2U);
        EXPECT_EQ(s.steps[0].mode, Mode::disassembly);
        EXPECT_EQ(s.steps[1].mode, Mode::assembly);
        EXPECT_EQ(s.directions,
                  (std::vector<std::optional<DirectionIndex>>{direction(m, "+z"), direction(m, "-z")}));
    }
    // A plan given only in its ordered form (as converted from the engine) costs the same.
    ReferenceRepairPlan ordered;
    ordered.disassembly = {{0b11, 0b10}};
    ordered.replaced = 0b01;
    ordered.replacement = ReplacementKind::spare_part;
    ordered.reassembly = {arc(0b11, 0b01, 0b10)};
    EXPECT_EQ(plan_cost(m, ordered, Criterion::changes), 14);
    EXPECT_EQ(ordered, repair_plans(m, 0, 0, false, kNoResources)[0]);
}

// --- several faulty parts, by hand -----------------------------------------------------------------

TEST(MultiFault, CompleteFourWithTwoFaultyParts) {
    // Complete product of 4 (every split feasible), p0 and p1 faulty, no modules. Goals: {p0},
    // {p1} and the sets without p0 and p1: {p2}, {p3}, {p2 p3}. D(S), the disassembly trees of
    // a non-goal S: a pair holding p0 or p1: 1; a triple: 3 (each of its three splits leaves a
    // pair or a goal); the root: the 4 splits off a single part × 3, and {p0 p1} | {p2 p3},
    // {p0 p2} | {p1 p3}, {p0 p3} | {p1 p2} once each: 15.
    // Reassembly joins the tips, a partition of the product into k pieces: (2k - 3)!! trees,
    // with 1, 3, 18 orders in all for k = 2, 3, 4. The trees, as (disassembly orders, k):
    //   p0 | {p1 p2 p3}, then p1 | {p2 p3}: (1, 3); p2 | {p1 p3} or p3 | {p1 p2}: (1, 4) twice.
    //   p1 | {p0 p2 p3}: the same.  p2 | {p0 p1 p3} and p3 | {p0 p1 p2}: (1, 4) three times each.
    //   {p0 p1} | {p2 p3}: (1, 3).  {p0 p2} | {p1 p3}, {p0 p3} | {p1 p2}: (2, 4), a real tree.
    // plans = 2 × (3 + 15 + 15) + 2 × 45 + 3 + 2 × 15 = 189;
    // sequences = 2 × (3 + 18 + 18) + 2 × 54 + 3 + 2 × (2 × 18) = 261.
    const Model m = complete(4);
    const RepairCounts c = repair_counts(m, FaultyParts{0b0011}, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 15);
    EXPECT_EQ(c.plans, 189);
    EXPECT_EQ(c.sequences, 261);
    EXPECT_EQ(disassembly_trees(m, FaultyParts{0b0011}, 0, false, kNoResources).size(), 15U);
    const std::vector<ReferenceRepairPlan> plans = repair_plans(m, FaultyParts{0b0011}, 0, false, kNoResources);
    ASSERT_EQ(plans.size(), 189U);
    mpz_class sequences = 0;
    std::size_t two_pieces = 0;
    for (const ReferenceRepairPlan& p : plans) {
        sequences += linear_orders(p.disassembly_tree, Mode::disassembly) * linear_orders(p.reassembly, Mode::assembly);
        // Without modules each faulty part comes out alone, by its spare.
        EXPECT_EQ(p.replaced_pieces, (std::vector<std::pair<Mask, ReplacementKind>>{
                                         {0b0001, ReplacementKind::spare_part}, {0b0010, ReplacementKind::spare_part}}));
        EXPECT_TRUE(p.disassembly.empty());  // two pieces: no ordered form
        EXPECT_EQ(p.replaced, 0U);
        two_pieces += p.replaced_pieces.size() == 2 ? 1 : 0;
        // Reassembly goals: the disassembly tips.
        EXPECT_EQ(tips_of(p.reassembly, 0b1111), tips_of(p.disassembly_tree, 0b1111));
    }
    EXPECT_EQ(sequences, 261);
    EXPECT_EQ(two_pieces, 189U);
}

TEST(MultiFault, CompleteFourWithTwoFaultyPartsAndAModule) {
    // As above with --modules and a spare module {p0 p1}. Spared: {p0 p1} (the faulty parts), so
    // {p0 p1} is an optional goal, and a spare module: where a tree reaches {p0 p1} it may stop
    // there, with two options, the module (reassembly goal {p0 p1}) and rebuilt (goals p0 and
    // p1), or split it as before. Three of the 15 trees reach {p0 p1}: {p0 p1} | {p2 p3};
    // p2 | {p0 p1 p3} then p3 | {p0 p1}; p3 | {p0 p1 p2} then p2 | {p0 p1}: 18 trees. Stopped
    // and rebuilt, they give what they gave split: 3, 15 and 15 plans with 3, 18 and 18 orders;
    // the module adds the trees of one piece fewer: 1, 3 and 3 plans, with 1, 3 and 3 orders.
    // plans = 189 + 33 + 7 = 229, sequences = 261 + 39 + 7 = 307.
    const Model m = complete(4, R"(, "spare_modules": [["p0", "p1"]])");
    const RepairCounts c = repair_counts(m, FaultyParts{0b0011}, 0, true, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 18);
    EXPECT_EQ(c.plans, 229);
    EXPECT_EQ(c.sequences, 307);
    std::size_t module_plans = 0, whole_pieces = 0;
    for (const ReferenceRepairPlan& p : repair_plans(m, FaultyParts{0b0011}, 0, true, kNoResources)) {
        if (p.replaced_pieces.size() != 1) continue;
        EXPECT_EQ(p.replaced_pieces[0].first, 0b0011U);
        EXPECT_EQ(p.replaced, 0b0011U);  // one piece: the ordered form too
        EXPECT_FALSE(p.disassembly.empty());
        module_plans += p.replacement == ReplacementKind::spare_module ? 1 : 0;
        ++whole_pieces;
    }
    EXPECT_EQ(module_plans, 7U);
    EXPECT_EQ(whole_pieces, 40U);
    EXPECT_EQ(replacement_options(m, FaultyParts{0b0011}, 0, true, 0b0011),
              (std::vector<ReplacementKind>{ReplacementKind::spare_module, ReplacementKind::rebuilt}));
    EXPECT_EQ(replacement_options(m, FaultyParts{0b0011}, 0, true, 0b0001),
              (std::vector<ReplacementKind>{ReplacementKind::spare_part}));
    EXPECT_TRUE(replacement_options(m, FaultyParts{0b0011}, 0, false, 0b0011).empty());
    // Without the module, {p0 p1} is still an optional goal (all spared) but only rebuilt: the
    // same 18 trees, 189 + 33 = 222 plans and 261 + 39 = 300 sequences.
    const RepairCounts plain = repair_counts(complete(4), FaultyParts{0b0011}, 0, true, kNoResources);
    EXPECT_EQ(plain.disassembly_trees, 18);
    EXPECT_EQ(plain.plans, 222);
    EXPECT_EQ(plain.sequences, 300);
}

TEST(MultiFault, EveryPartFaulty) {
    // Every part faulty, complete product of 4: the disassembly goes down to single parts (the
    // 15 full trees, 18 orders in all) and so does reassembly: 15 × 15 plans, 18 × 18 sequences.
    const RepairCounts c = repair_counts(complete(4), FaultyParts{0b1111}, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 15);
    EXPECT_EQ(c.plans, 225);
    EXPECT_EQ(c.sequences, 324);
    EXPECT_THROW((void)repair_counts(complete(4), FaultyParts{0}, 0, false, kNoResources), std::invalid_argument);
    EXPECT_THROW((void)repair_counts(complete(4), FaultyParts{0b10000}, 0, false, kNoResources), std::invalid_argument);
}

// --- single fault against multi-fault with one part ---------------------------------------------

TEST(MultiFault, SingleFaultFunctionsEqualTheGeneralOnesOnRandomModels) {
    RandomModelOptions o;
    o.max_parts = 5;
    std::size_t with_plans = 0;
    for (std::uint64_t seed = 0; seed < 100; ++seed) {
        const Model m = parse(random_model_json(seed, o));
        const std::size_t n = m.parts.size();
        for (PartIndex f = 0; f < n; ++f) {
            for (bool modules : {false, true}) {
                const Mask extra = (seed + f) % 3 == 0 ? part_bit((f + 1) % n) : 0;
                SCOPED_TRACE("seed " + std::to_string(seed) + " part " + std::to_string(f) + (modules ? " modules" : ""));
                const RepairCounts one = repair_counts(m, f, extra, modules, m.resources);
                const RepairCounts general = repair_counts(m, FaultyParts{part_bit(f)}, extra, modules, m.resources);
                ASSERT_EQ(one.disassembly_trees, general.disassembly_trees);
                ASSERT_EQ(one.plans, general.plans);
                ASSERT_EQ(one.sequences, general.sequences);
                ASSERT_EQ(disassembly_trees(m, f, extra, modules, m.resources),
                          disassembly_trees(m, FaultyParts{part_bit(f)}, extra, modules, m.resources));
                if (one.plans > 5000) continue;
                with_plans += one.plans > 0 ? 1 : 0;
                const std::vector<ReferenceRepairPlan> a = repair_plans(m, f, extra, modules, m.resources);
                const std::vector<ReferenceRepairPlan> b = repair_plans(m, FaultyParts{part_bit(f)}, extra, modules, m.resources);
                ASSERT_EQ(a, b);
                for (std::size_t k = 0; k < a.size(); ++k) {
                    // Field by field, not only through general_form.
                    ASSERT_EQ(a[k].disassembly, b[k].disassembly);
                    ASSERT_EQ(a[k].replaced, b[k].replaced);
                    ASSERT_EQ(a[k].replacement, b[k].replacement);
                    ASSERT_EQ(a[k].disassembly_tree, b[k].disassembly_tree);
                    ASSERT_EQ(a[k].replaced_pieces, b[k].replaced_pieces);
                    ASSERT_EQ(a[k].reassembly, b[k].reassembly);
                    ASSERT_EQ(b[k].replaced_pieces.size(), 1U);
                }
            }
        }
    }
    EXPECT_GT(with_plans, 150U);
}

// --- random models with costs ----------------------------------------------------------------------

TEST(CostReferenceRandom, CostsOptionKeepsTheProduct) {
    RandomModelOptions with;
    with.costs = true;
    std::size_t timed = 0;
    std::size_t costed = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        EXPECT_EQ(random_model_json(seed, with), random_model_json(seed, with));
        const Model plain = parse(random_model_json(seed));
        const Model m = parse(random_model_json(seed, with));
        // The same product: same parts, contacts, attachments, annotations, so the same counts.
        ASSERT_EQ(m.parts.size(), plain.parts.size());
        ASSERT_EQ(m.contacts.size(), plain.contacts.size());
        ASSERT_EQ(m.attachments.size(), plain.attachments.size());
        ASSERT_EQ(m.tasks.size(), plain.tasks.size());
        for (Mode mode : {Mode::assembly, Mode::disassembly})
            EXPECT_EQ(full_counts(m, mode, m.resources).trees, full_counts(plain, mode, plain.resources).trees);
        for (const Attachment& a : m.attachments) timed += a.time.assembly + a.time.disassembly > 0 ? 1 : 0;
        for (const TaskAnnotation& a : m.tasks) timed += a.time.assembly + a.time.disassembly > 0 ? 1 : 0;
        const Costs& c = m.costs;
        if (c.replace > 0 || c.tool_change > 0 || c.direction_change > 0 || c.task.assembly != 1 || c.task.disassembly != 1)
            ++costed;
        // Whole seconds.
        for (double v : {c.replace, c.tool_change, c.direction_change, c.task.assembly, c.task.disassembly})
            EXPECT_EQ(v, std::floor(v));
        // Without the option: the defaults.
        EXPECT_EQ(plain.costs.task.assembly, 1);
        EXPECT_EQ(plain.costs.replace, 0);
        for (const Attachment& a : plain.attachments) EXPECT_EQ(a.time.assembly + a.time.disassembly, 0);
    }
    EXPECT_GT(timed, 30U);
    EXPECT_GT(costed, 40U);
}

// The least penalty over every direction choice, by plain enumeration; nullopt when there are
// more than `limit` choices.
std::optional<double> enumerated_least_penalty(const Model& m, const std::vector<Step>& seq, std::size_t limit) {
    std::vector<std::vector<std::optional<DirectionIndex>>> choices;
    std::size_t product = 1;
    for (const Step& s : seq) {
        std::vector<std::optional<DirectionIndex>> c;
        for (DirectionIndex d : moving_directions(m, s.mode, s.task)) c.emplace_back(d);
        if (c.empty()) c.emplace_back(std::nullopt);
        product *= c.size();
        if (product > limit) return std::nullopt;
        choices.push_back(std::move(c));
    }
    std::optional<double> best;
    std::vector<std::optional<DirectionIndex>> pick(seq.size());
    std::function<void(std::size_t)> go = [&](std::size_t k) {
        if (k == seq.size()) {
            const double v = change_penalty(m, seq, pick);
            if (!best || v < *best) best = v;
            return;
        }
        for (const auto& c : choices[k]) {
            pick[k] = c;
            go(k + 1);
        }
    };
    go(0);
    return best;
}

TEST(CostReferenceRandom, PropertiesAndDirectionChoiceByEnumeration) {
    RandomModelOptions o;
    o.costs = true;
    o.max_parts = 4;
    std::size_t enumerated = 0;
    std::size_t plans_seen = 0;
    for (std::uint64_t seed = 0; seed < 80; ++seed) {
        const Model m = parse(random_model_json(seed, o));
        SCOPED_TRACE("seed " + std::to_string(seed));
        const double change_bound = m.costs.tool_change + m.costs.direction_change;
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            for (const Tree& t : full_trees(m, mode, m.resources)) {
                const double time = plan_cost(m, t, mode, Criterion::time);
                EXPECT_EQ(plan_cost(m, t, mode, Criterion::tasks), static_cast<double>(t.size()));
                EXPECT_LE(plan_cost(m, t, mode, Criterion::makespan), time);
                const double changes = plan_cost(m, t, mode, Criterion::changes);
                EXPECT_GE(changes, time);
                EXPECT_LE(changes, time + change_bound * static_cast<double>(t.size()));
                double least = -1;
                for (const auto& order : all_linear_orders(t, mode)) {
                    std::vector<Step> seq;
                    for (const Hyperarc& h : order) seq.push_back({h, mode});
                    const ChosenSequence c = least_change_directions(m, seq);
                    if (const auto e = enumerated_least_penalty(m, seq, 20000)) {
                        EXPECT_EQ(c.penalty, *e);
                        ++enumerated;
                    }
                    if (least < 0 || c.penalty < least) least = c.penalty;
                }
                EXPECT_EQ(changes, time + least);
            }
        }
        for (PartIndex f = 0; f < m.parts.size(); ++f) {
            const std::vector<ReferenceRepairPlan> plans = repair_plans(m, f, 0, seed % 2 == 0, m.resources);
            for (const ReferenceRepairPlan& p : plans) {
                ++plans_seen;
                const double time = plan_cost(m, p, Criterion::time);
                const double tasks = plan_cost(m, p, Criterion::tasks);
                EXPECT_EQ(tasks, static_cast<double>(p.disassembly.size() + p.reassembly.size()));
                EXPECT_LE(plan_cost(m, p, Criterion::makespan), time);
                const ChosenSequence best = least_change_sequence(m, p);
                EXPECT_EQ(plan_cost(m, p, Criterion::changes), time + best.penalty);
                EXPECT_EQ(static_cast<double>(best.steps.size()), tasks);
                if (const auto e = enumerated_least_penalty(m, best.steps, 20000)) {
                    EXPECT_EQ(best.penalty, *e);
                }
            }
            // all_plan_costs lists in repair_plans order.
            const std::vector<double> costs = all_plan_costs(m, f, 0, seed % 2 == 0, m.resources, Criterion::time);
            ASSERT_EQ(costs.size(), plans.size());
            for (std::size_t k = 0; k < plans.size(); ++k) EXPECT_EQ(costs[k], plan_cost(m, plans[k], Criterion::time));
        }
    }
    EXPECT_GT(enumerated, 200U);
    EXPECT_GT(plans_seen, 200U);
}

TEST(CostReferenceRandom, CostedListsAreSortedAndComplete) {
    RandomModelOptions o;
    o.costs = true;
    o.max_parts = 4;
    for (std::uint64_t seed = 0; seed < 30; ++seed) {
        const Model m = parse(random_model_json(seed, o));
        for (Criterion c : kCriteria) {
            const std::vector<CostedRepairPlan> listed = costed_repair_plans(m, 0, 0, true, m.resources, c);
            const std::vector<ReferenceRepairPlan> plans = repair_plans(m, 0, 0, true, m.resources);
            ASSERT_EQ(listed.size(), plans.size());
            for (std::size_t k = 1; k < listed.size(); ++k) {
                EXPECT_LE(listed[k - 1].cost, listed[k].cost);
                if (listed[k - 1].cost == listed[k].cost) {
                    EXPECT_LT(listed[k - 1].plan, listed[k].plan);
                }
            }
            std::vector<double> costs;
            for (const CostedRepairPlan& p : listed) costs.push_back(p.cost);
            EXPECT_EQ(costs, sorted(all_plan_costs(m, 0, 0, true, m.resources, c))) << to_string(c);
        }
    }
}

}  // namespace
}  // namespace aoplan::reference
