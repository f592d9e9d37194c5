// Tests of the brute-force reference itself: DESIGN §8's closed formulas and known answers, and
// small hand-worked cases for each rule of §3 and §4. Once these pass, the reference can stand
// as the independent answer the engine is compared with.

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <map>
#include <optional>
#include <set>
#include <tuple>
#include <string>
#include <vector>

#include "aoplan/io/model_loader.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_model.hpp"

namespace aoplan::reference {
namespace {

const std::optional<Resources> kNoResources;

// --- model text ---------------------------------------------------------------------------

std::string pid(std::size_t i) { return "\"p" + std::to_string(i) + "\""; }

std::string parts_json(std::size_t n) {
    std::string out = "[";
    for (std::size_t i = 0; i < n; ++i) out += std::string(i ? ", " : "") + "{\"id\": " + pid(i) + "}";
    return out + "]";
}

std::string model_json(std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& contacts,
                       const std::string& more = "") {
    std::string c = "[";
    for (std::size_t k = 0; k < contacts.size(); ++k)
        c += std::string(k ? ", " : "") + "{\"parts\": [" + pid(contacts[k].first) + ", " + pid(contacts[k].second) +
             "]}";
    c += "]";
    return "{\"name\": \"t\", \"parts\": " + parts_json(n) + ", \"contacts\": " + c + more + "}";
}

Model parse(const std::string& text) { return parse_model(text, "test"); }

Model complete(std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> c;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) c.emplace_back(i, j);
    return parse(model_json(n, c));
}

Model chain(std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> c;
    for (std::size_t i = 0; i + 1 < n; ++i) c.emplace_back(i, i + 1);
    return parse(model_json(n, c));
}

Model star(std::size_t n) {
    std::vector<std::pair<std::size_t, std::size_t>> c;
    for (std::size_t i = 1; i < n; ++i) c.emplace_back(0, i);
    return parse(model_json(n, c));
}

// The four-part product of the AND/OR paper (DESIGN §8).
Model four_part() {
    return parse(R"({"name": "four", "parts": [{"id": "a"}, {"id": "b"}, {"id": "c"}, {"id": "d"}],
        "contacts": [{"parts": ["a", "b"]}, {"parts": ["a", "c"]}, {"parts": ["b", "c"]},
                     {"parts": ["b", "d"]}, {"parts": ["c", "d"]}],
        "tasks": [{"split": [["b"], ["a", "c", "d"]], "feasible": false},
                  {"split": [["c"], ["a", "b", "d"]], "feasible": false}]})");
}

// --- formulas -------------------------------------------------------------------------------

mpz_class factorial(unsigned long n) {
    mpz_class r = 1;
    for (unsigned long k = 2; k <= n; ++k) r *= k;
    return r;
}
mpz_class double_factorial(long n) {
    mpz_class r = 1;
    for (long k = n; k > 1; k -= 2) r *= static_cast<unsigned long>(k);
    return r;
}
mpz_class catalan(unsigned long n) { return factorial(2 * n) / (factorial(n + 1) * factorial(n)); }
mpz_class power(unsigned long b, unsigned long e) {
    mpz_class r = 1;
    for (unsigned long k = 0; k < e; ++k) r *= b;
    return r;
}

void expect_counts(const GraphCounts& c, const mpz_class& nodes, const mpz_class& hyperarcs, const mpz_class& trees,
                   const mpz_class& sequences, const std::string& what) {
    EXPECT_EQ(mpz_class(static_cast<unsigned long>(c.nodes)), nodes) << what;
    EXPECT_EQ(mpz_class(static_cast<unsigned long>(c.hyperarcs)), hyperarcs) << what;
    EXPECT_EQ(c.trees, trees) << what;
    EXPECT_EQ(c.sequences, sequences) << what;
}

// --- DESIGN §8 ------------------------------------------------------------------------------

TEST(ReferenceKnownAnswers, CompleteProduct) {
    for (unsigned long n = 2; n <= 6; ++n) {
        const Model m = complete(n);
        const mpz_class nodes = power(2, n) - 1;
        const mpz_class hyperarcs = (power(3, n) - power(2, n + 1) + 1) / 2;
        const mpz_class trees = double_factorial(static_cast<long>(2 * n) - 3);
        const mpz_class sequences = factorial(n) * factorial(n - 1) / power(2, n - 1);
        for (Mode mode : {Mode::assembly, Mode::disassembly})
            expect_counts(full_counts(m, mode, kNoResources), nodes, hyperarcs, trees, sequences,
                          "complete n=" + std::to_string(n));
    }
}

TEST(ReferenceKnownAnswers, Chain) {
    for (unsigned long n = 2; n <= 7; ++n) {
        const Model m = chain(n);
        for (Mode mode : {Mode::assembly, Mode::disassembly})
            expect_counts(full_counts(m, mode, kNoResources), n * (n + 1) / 2, (n * n * n - n) / 6, catalan(n - 1),
                          factorial(n - 1), "chain n=" + std::to_string(n));
    }
}

TEST(ReferenceKnownAnswers, Star) {
    for (unsigned long n = 2; n <= 7; ++n) {
        const Model m = star(n);
        const mpz_class hyperarcs = mpz_class(n - 1) * power(2, n - 2);
        for (Mode mode : {Mode::assembly, Mode::disassembly})
            expect_counts(full_counts(m, mode, kNoResources), mpz_class(n) + power(2, n - 1) - 1, hyperarcs,
                          factorial(n - 1), factorial(n - 1), "star n=" + std::to_string(n));
    }
}

TEST(ReferenceKnownAnswers, CompleteProductRepair) {
    const unsigned long disassembly[] = {1, 3, 13, 75, 541};
    const unsigned long plans[] = {1, 7, 109, 3103, 140941};
    const unsigned long sequences[] = {1, 7, 127, 5011, 369991};
    for (std::size_t n = 2; n <= 6; ++n) {
        const Model m = complete(n);
        // Every part for the small products (all alike by symmetry); one part for n = 6.
        const std::size_t faulty_parts = n <= 4 ? n : 1;
        for (std::size_t f = 0; f < faulty_parts; ++f) {
            const RepairCounts c = repair_counts(m, f, 0, false, kNoResources);
            const std::string what = "complete n=" + std::to_string(n) + " part " + std::to_string(f);
            EXPECT_EQ(c.disassembly_trees, disassembly[n - 2]) << what;
            EXPECT_EQ(c.plans, plans[n - 2]) << what;
            EXPECT_EQ(c.sequences, sequences[n - 2]) << what;
        }
    }
}

TEST(ReferenceKnownAnswers, FourPartProduct) {
    const Model m = four_part();
    for (Mode mode : {Mode::assembly, Mode::disassembly})
        expect_counts(full_counts(m, mode, kNoResources), 12, 15, 8, 10, "four-part");
    // a and d are alike (swap a<->d, b<->c), and so are b and c.
    for (PartIndex f : {PartIndex{0}, PartIndex{3}}) {
        const RepairCounts c = repair_counts(m, f, 0, false, kNoResources);
        EXPECT_EQ(c.disassembly_trees, 6) << f;
        EXPECT_EQ(c.plans, 23) << f;
        EXPECT_EQ(c.sequences, 27) << f;
    }
    for (PartIndex f : {PartIndex{1}, PartIndex{2}}) {
        const RepairCounts c = repair_counts(m, f, 0, false, kNoResources);
        EXPECT_EQ(c.disassembly_trees, 8) << f;
        EXPECT_EQ(c.plans, 40) << f;
        EXPECT_EQ(c.sequences, 48) << f;
    }
}

// --- the explicit lists agree with the counts -------------------------------------------------

std::set<Mask> tips(const Tree& t, Mask root) {
    std::set<Mask> parents;
    std::set<Mask> children{root};
    for (const auto& [p, c] : t) {
        parents.insert(p);
        children.insert(c.first);
        children.insert(c.second);
    }
    std::set<Mask> out;
    for (Mask c : children)
        if (parents.count(c) == 0) out.insert(c);
    return out;
}

// Checks every listed tree and plan against the rules, and the lists against the counts.
void check_lists(const Model& m, const std::optional<Resources>& resources, bool repairs, bool modules) {
    const Mask root = whole_product(m);
    std::map<std::tuple<Mode, Mask, Mask>, bool> known;  // is_task, remembered: plans share hyperarcs
    auto task = [&](Mode mode, Mask a, Mask b) {
        auto it = known.find({mode, a, b});
        if (it == known.end()) it = known.emplace(std::tuple{mode, a, b}, is_task(m, mode, a, b, resources)).first;
        return it->second;
    };
    for (Mode mode : {Mode::assembly, Mode::disassembly}) {
        const GraphCounts c = full_counts(m, mode, resources);
        const std::vector<Tree> trees = full_trees(m, mode, resources);
        ASSERT_EQ(c.trees, static_cast<unsigned long>(trees.size()));
        mpz_class sequences = 0;
        for (const Tree& t : trees) {
            sequences += linear_orders(t, mode);
            for (Mask tip : tips(t, root)) EXPECT_EQ(std::popcount(tip), 1);
            for (const auto& [p, ch] : t) {
                EXPECT_LT(ch.first, ch.second);
                EXPECT_EQ(ch.first | ch.second, p);
                EXPECT_TRUE(task(mode, ch.first, ch.second));
            }
        }
        EXPECT_EQ(c.sequences, sequences);
        EXPECT_EQ(std::set<Tree>(trees.begin(), trees.end()).size(), trees.size());
    }
    if (!repairs) return;
    for (PartIndex f = 0; f < m.parts.size(); ++f) {
        const RepairCounts c = repair_counts(m, f, 0, modules, resources);
        const std::vector<ReferenceRepairPlan> plans = repair_plans(m, f, 0, modules, resources);
        ASSERT_EQ(c.plans, static_cast<unsigned long>(plans.size()));
        EXPECT_EQ(c.disassembly_trees,
                  static_cast<unsigned long>(disassembly_trees(m, f, 0, modules, resources).size()));
        mpz_class sequences = 0;
        for (const ReferenceRepairPlan& p : plans) {
            sequences += linear_orders(p.reassembly, Mode::assembly);
            std::set<Mask> goals;
            Mask holder = root;
            for (const auto& [before, removed] : p.disassembly) {
                EXPECT_EQ(before, holder);
                EXPECT_EQ(removed & part_bit(f), 0U);
                const Mask kept = before & ~removed;
                EXPECT_TRUE(task(Mode::disassembly, std::min(removed, kept), std::max(removed, kept)));
                goals.insert(removed);
                holder = before & ~removed;
            }
            EXPECT_EQ(holder, p.replaced);
            EXPECT_NE(p.replaced & part_bit(f), 0U);
            if (p.replacement == ReplacementKind::rebuilt) {
                for (PartIndex i = 0; i < m.parts.size(); ++i)
                    if ((p.replaced >> i) & 1U) goals.insert(part_bit(i));
            } else {
                goals.insert(p.replaced);
            }
            EXPECT_EQ(tips(p.reassembly, root), goals);
            for (const auto& [parent, ch] : p.reassembly)
                EXPECT_TRUE(task(Mode::assembly, ch.first, ch.second));
        }
        EXPECT_EQ(c.sequences, sequences);
        EXPECT_EQ(std::set<ReferenceRepairPlan>(plans.begin(), plans.end()).size(), plans.size());
    }
}

TEST(ReferenceLists, AgreeWithCounts) {
    check_lists(four_part(), kNoResources, true, false);
    check_lists(complete(4), kNoResources, true, false);
    check_lists(chain(5), kNoResources, true, false);
    check_lists(star(5), kNoResources, true, false);
}

TEST(ReferenceLists, LinearOrdersByHand) {
    // {0 1 2 3} -> {0 1} + {2 3}, then each pair split: the two pair tasks in either order.
    const Tree balanced{{0b1111, {0b0011, 0b1100}}, {0b0011, {0b0001, 0b0010}}, {0b1100, {0b0100, 0b1000}}};
    EXPECT_EQ(linear_orders(balanced, Mode::disassembly), 2);
    EXPECT_EQ(linear_orders(balanced, Mode::assembly), 2);
    const Tree chained{{0b111, {0b001, 0b110}}, {0b110, {0b010, 0b100}}};
    EXPECT_EQ(linear_orders(chained, Mode::disassembly), 1);
    EXPECT_EQ(linear_orders(Tree{}, Mode::assembly), 1);
    const Tree wide{{0b111111, {0b000011, 0b111100}},
                    {0b111100, {0b001100, 0b110000}},
                    {0b000011, {0b000001, 0b000010}},
                    {0b001100, {0b000100, 0b001000}},
                    {0b110000, {0b010000, 0b100000}}};
    // Disassembly poset: top < {0 1} task, top < {2 3 4 5} task < each of its pair tasks. After
    // the top: the {2 3 4 5} task, then its two pair tasks in 2 orders, with the {0 1} task in
    // any of 4 places: 8.
    EXPECT_EQ(linear_orders(wide, Mode::disassembly), 8);
    EXPECT_EQ(linear_orders(wide, Mode::assembly), 8);
}

// --- §3 rule by rule, hand-worked ---------------------------------------------------------------

TEST(ReferenceRules, BlockedFromContactsAndBlocking) {
    const Model m = parse(R"({"parts": [{"id": "p0"}, {"id": "p1"}, {"id": "p2"}],
        "contacts": [{"parts": ["p0", "p1"], "free": ["+z"]}, {"parts": ["p1", "p2"]}],
        "blocking": [{"part": "p0", "by": "p2", "directions": ["+x"]}]})");
    auto direction = [&](const std::string& name) {
        for (DirectionIndex d = 0; d < m.directions.size(); ++d)
            if (m.directions[d].name == name) return d;
        ADD_FAILURE() << "no direction " << name;
        return DirectionIndex{0};
    };
    const DirectionIndex px = direction("+x");
    const DirectionIndex mx = direction("-x");
    const DirectionIndex pz = direction("+z");
    const DirectionIndex mz = direction("-z");
    for (DirectionIndex d = 0; d < m.directions.size(); ++d) {
        EXPECT_EQ(blocked(m, 0, 1, d), d != pz) << m.directions[d].name;
        EXPECT_EQ(blocked(m, 1, 0, d), d != mz) << m.directions[d].name;
        EXPECT_FALSE(blocked(m, 1, 2, d));  // a contact without `free` constrains nothing
        EXPECT_FALSE(blocked(m, 2, 1, d));
        EXPECT_EQ(blocked(m, 0, 2, d), d == px);
        EXPECT_EQ(blocked(m, 2, 0, d), d == mx);
    }
    // p0 leaves {p1 p2} along +z only; {p0 p1} leaves p2 along anything; p1 | {p0 p2} is not
    // admissible ({p0 p2} is not connected).
    EXPECT_TRUE(is_task(m, Mode::disassembly, 0b001, 0b110, kNoResources));
    EXPECT_TRUE(is_task(m, Mode::disassembly, 0b011, 0b100, kNoResources));
    EXPECT_FALSE(is_task(m, Mode::disassembly, 0b010, 0b101, kNoResources));
    EXPECT_FALSE(admissible(m, 0b101));
    EXPECT_TRUE(admissible(m, 0b100));
}

TEST(ReferenceRules, GeometryAndAnnotations) {
    // Blocked along every direction: no task unless an annotation declares it feasible.
    const std::string all = R"(["+x", "-x", "+y", "-y", "+z", "-z"])";
    const std::string stuck = R"({"parts": [{"id": "p0"}, {"id": "p1"}], "contacts": [{"parts": ["p0", "p1"]}],
        "blocking": [{"part": "p0", "by": "p1", "directions": )" + all + "}]";
    const GraphCounts none = full_counts(parse(stuck + "}"), Mode::assembly, kNoResources);
    EXPECT_EQ(none.nodes, 1U);
    EXPECT_EQ(none.hyperarcs, 0U);
    EXPECT_EQ(none.trees, 0);
    const std::string declared = R"(, "tasks": [{"split": [["p1"], ["p0"]], "feasible": true}]})";
    EXPECT_EQ(full_counts(parse(stuck + declared), Mode::assembly, kNoResources).trees, 1);
    // One free direction is enough.
    const Model one = parse(R"({"parts": [{"id": "p0"}, {"id": "p1"}],
        "contacts": [{"parts": ["p0", "p1"], "free": ["-y"]}]})");
    EXPECT_EQ(full_counts(one, Mode::disassembly, kNoResources).trees, 1);
    // feasible: false removes a split; the three-part complete product loses the split 0 | 1 2.
    const Model cut = parse(model_json(3, {{0, 1}, {0, 2}, {1, 2}},
                                       R"(, "tasks": [{"split": [["p1", "p2"], ["p0"]], "feasible": false}])"));
    const GraphCounts c = full_counts(cut, Mode::assembly, kNoResources);
    EXPECT_EQ(c.nodes, 6U);  // root, {0 1}, {0 2}, singles
    EXPECT_EQ(c.hyperarcs, 4U);
    EXPECT_EQ(c.trees, 2);
}

TEST(ReferenceRules, ConnectionAndUnstable) {
    // An attachment connects all its parts pairwise: three parts, no contacts.
    const Model glued = parse(R"({"parts": [{"id": "p0"}, {"id": "p1"}, {"id": "p2"}],
        "attachments": [{"id": "g", "type": "glue", "parts": ["p0", "p1", "p2"]}]})");
    expect_counts(full_counts(glued, Mode::assembly, kNoResources), 7, 6, 3, 3, "glued");
    // Unstable {p0 p1}: the complete product of three loses that node.
    const Model shaky = parse(model_json(3, {{0, 1}, {0, 2}, {1, 2}}, R"(, "unstable": [["p1", "p0"]])"));
    expect_counts(full_counts(shaky, Mode::disassembly, kNoResources), 6, 4, 2, 2, "unstable");
    // A product in two pieces: the root splits into them (rule 1 asks nothing of the root).
    const Model apart = parse(model_json(4, {{0, 1}, {2, 3}}));
    expect_counts(full_counts(apart, Mode::assembly, kNoResources), 7, 3, 1, 2, "two pieces");
}

TEST(ReferenceRules, PermanentAttachment) {
    const Model m = parse(R"({"parts": [{"id": "p0"}, {"id": "p1"}, {"id": "p2"}],
        "contacts": [{"parts": ["p0", "p1"]}, {"parts": ["p1", "p2"]}],
        "attachments": [{"id": "w", "type": "weld", "parts": ["p0", "p1"], "permanent": true}]})");
    // Disassembly can only take p2 off; assembly is the plain chain.
    expect_counts(full_counts(m, Mode::disassembly, kNoResources), 3, 1, 0, 0, "disassembly");
    expect_counts(full_counts(m, Mode::assembly, kNoResources), 6, 4, 2, 2, "assembly");
    // p0 cannot be released from p1; p2 comes off and goes back on.
    RepairCounts c = repair_counts(m, 0, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 0);
    EXPECT_EQ(c.plans, 0);
    c = repair_counts(m, 2, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 1);
    EXPECT_EQ(c.plans, 1);
    // With p1 spared too and --modules, {p0 p1} is a goal: replace it rebuilt from p0 and p1
    // (assembly may make the weld), then reassemble the chain either way.
    c = repair_counts(m, 0, part_bit(1), true, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 1);
    EXPECT_EQ(c.plans, 2);
    EXPECT_EQ(c.sequences, 2);
}

TEST(ReferenceRules, Resources) {
    const std::string base = R"({"parts": [{"id": "p0"}, {"id": "p1"}], "contacts": [{"parts": ["p0", "p1"]}],
        "attachments": [{"id": "b", "type": "bolt", "parts": ["p0", "p1"],
            "requires": {"disassembly": {"torque": 4.5, "tools": ["hex-4"]}, "assembly": {"torque": 6}}}])";
    const Model m = parse(base + "}");
    auto trees = [&](Mode mode, const std::optional<Resources>& r) { return full_counts(m, mode, r).trees; };
    EXPECT_EQ(trees(Mode::disassembly, kNoResources), 1);
    EXPECT_EQ(trees(Mode::disassembly, Resources{{"hex-4"}, {{"torque", 5}}}), 1);
    EXPECT_EQ(trees(Mode::disassembly, Resources{{"hex-4"}, {{"torque", 4.5}}}), 1);  // <= fits
    EXPECT_EQ(trees(Mode::disassembly, Resources{{"hex-4"}, {{"torque", 4}}}), 0);
    EXPECT_EQ(trees(Mode::disassembly, Resources{{}, {{"torque", 5}}}), 0);            // tool missing
    EXPECT_EQ(trees(Mode::disassembly, Resources{{"hex-4"}, {{"force", 50}}}), 0);     // torque not named
    EXPECT_EQ(trees(Mode::assembly, Resources{{}, {{"torque", 5}}}), 0);               // assembly needs 6
    EXPECT_EQ(trees(Mode::assembly, Resources{{}, {{"torque", 6}}}), 1);
    // The annotation's requirement is united with the attachment's (maximum per quantity).
    const Model noted = parse(base + R"(, "tasks": [{"split": [["p0"], ["p1"]],
        "requires": {"disassembly": {"torque": 3, "gripper_opening": 300, "tools": ["torx-20"]}}}]})");
    const Requirement need = task_requirement(noted, Mode::disassembly, 0b01, 0b10);
    EXPECT_EQ(need.tools, (std::set<std::string>{"hex-4", "torx-20"}));
    EXPECT_EQ(need.quantities, (std::map<std::string, double>{{"torque", 4.5}, {"gripper_opening", 300}}));
    EXPECT_EQ(full_counts(noted, Mode::disassembly, Resources{{"hex-4", "torx-20"}, {{"torque", 5}, {"gripper_opening", 250}}})
                  .trees,
              0);
    EXPECT_EQ(full_counts(noted, Mode::disassembly, Resources{{"hex-4", "torx-20"}, {{"torque", 5}, {"gripper_opening", 300}}})
                  .trees,
              1);
    // An attachment with parts outside the node and on one side only adds nothing.
    const Model three = parse(R"({"parts": [{"id": "p0"}, {"id": "p1"}, {"id": "p2"}],
        "contacts": [{"parts": ["p0", "p1"]}, {"parts": ["p1", "p2"]}],
        "attachments": [{"id": "b", "type": "bolt", "parts": ["p0", "p2"], "requires": {"disassembly": {"torque": 9}}}]})");
    EXPECT_TRUE(task_requirement(three, Mode::disassembly, 0b001, 0b010).empty());
    EXPECT_EQ(task_requirement(three, Mode::disassembly, 0b001, 0b110).quantities.at("torque"), 9);
}

// --- §4 hand-worked repairs -----------------------------------------------------------------------

TEST(ReferenceRepair, ModulesAndRebuilding) {
    const Model plain = complete(3);
    // Without --modules: the §8 answer.
    RepairCounts c = repair_counts(plain, 0, part_bit(1), false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 3);
    EXPECT_EQ(c.plans, 7);
    // With --modules and p1 spared, {p0 p1} is an optional goal: root -> {0 1}+{2} stops there
    // (rebuilt: 3 reassembly trees) or goes on to {0}+{1} (3); root -> {0}+{1 2} (1); root ->
    // {0 2}+{1} -> {0}+{2} (3). Each disassembly is a chain and each reassembly tree of three
    // parts has one order.
    c = repair_counts(plain, 0, part_bit(1), true, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 4);
    EXPECT_EQ(c.plans, 10);
    EXPECT_EQ(c.sequences, 10);
    // Spares in the model work like extra spares.
    const Model spared = parse(model_json(3, {{0, 1}, {0, 2}, {1, 2}}, R"(, "spares": ["p1"])"));
    EXPECT_EQ(repair_plans(spared, 0, 0, true, kNoResources), repair_plans(plain, 0, part_bit(1), true, kNoResources));
    // Also a spare module {p0 p1}: a second option where the tree stops at {p0 p1} (its pieces
    // {0 1} and {2} join one way): 10 + 1.
    const Model both = parse(model_json(3, {{0, 1}, {0, 2}, {1, 2}}, R"(, "spares": ["p1"], "spare_modules": [["p0", "p1"]])"));
    c = repair_counts(both, 0, 0, true, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 4);
    EXPECT_EQ(c.plans, 11);
    EXPECT_EQ(c.sequences, 11);
    const std::vector<ReferenceRepairPlan> plans = repair_plans(both, 0, 0, true, kNoResources);
    std::size_t module_plans = 0;
    for (const ReferenceRepairPlan& p : plans) {
        if (p.replacement != ReplacementKind::spare_module) continue;
        ++module_plans;
        EXPECT_EQ(p.replaced, 0b011U);
        EXPECT_EQ(p.disassembly, (std::vector<std::pair<Mask, Mask>>{{0b111, 0b100}}));
        EXPECT_EQ(p.reassembly, (Tree{{0b111, {0b011, 0b100}}}));
    }
    EXPECT_EQ(module_plans, 1U);
    // A spare module alone (p1 not spared): at {p0 p1} the module swap (1) or going on (3), and
    // the other two trees as before (1 + 3).
    const Model module_only = parse(model_json(3, {{0, 1}, {0, 2}, {1, 2}}, R"(, "spare_modules": [["p0", "p1"]])"));
    c = repair_counts(module_only, 0, 0, true, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 4);
    EXPECT_EQ(c.plans, 8);
    EXPECT_EQ(c.sequences, 8);
    // Without --modules the module is ignored.
    EXPECT_EQ(repair_counts(module_only, 0, 0, false, kNoResources).plans, 7);
}

TEST(ReferenceRepair, RootMayBeSwappedWhole) {
    // Everything spared and the whole product a module: no disassembly at all, with two options
    // (the module, or rebuilt from its two parts), or p1 taken off and p0 replaced alone.
    const Model m = parse(model_json(2, {{0, 1}}, R"(, "spares": ["p1"], "spare_modules": [["p0", "p1"]])"));
    const std::vector<ReferenceRepairPlan> plans = repair_plans(m, 0, 0, true, kNoResources);
    ASSERT_EQ(plans.size(), 3U);
    std::size_t whole = 0;
    for (const ReferenceRepairPlan& p : plans) {
        if (!p.disassembly.empty()) {
            EXPECT_EQ(p.disassembly, (std::vector<std::pair<Mask, Mask>>{{0b11, 0b10}}));
            EXPECT_EQ(p.replaced, 0b01U);
            EXPECT_EQ(p.replacement, ReplacementKind::spare_part);
            continue;
        }
        ++whole;
        EXPECT_EQ(p.replaced, 0b11U);
        if (p.replacement == ReplacementKind::spare_module) {
            EXPECT_TRUE(p.reassembly.empty());
        } else {
            EXPECT_EQ(p.replacement, ReplacementKind::rebuilt);
            EXPECT_EQ(p.reassembly, (Tree{{0b11, {0b01, 0b10}}}));
        }
    }
    EXPECT_EQ(whole, 2U);
    const RepairCounts c = repair_counts(m, 0, 0, true, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 2);
    EXPECT_EQ(c.plans, 3);
    EXPECT_EQ(c.sequences, 3);
}

TEST(ReferenceRepair, ReassemblyNeedNotMirror) {
    // Chain p0 - p1 - p2, faulty p1: take p0 off then p2 (or p2 then p0); reassemble either way.
    const Model m = chain(3);
    const std::vector<ReferenceRepairPlan> plans = repair_plans(m, 1, 0, false, kNoResources);
    ASSERT_EQ(plans.size(), 4U);
    const RepairCounts c = repair_counts(m, 1, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 2);
    EXPECT_EQ(c.sequences, 4);
}

TEST(ReferenceRepair, PlansCarryBothForms) {
    // Single-fault plans carry the ordered form and the general form, and a plan given in its
    // ordered form only (as converted from the engine's output) compares equal to it.
    const Model m = chain(3);
    for (const ReferenceRepairPlan& p : repair_plans(m, 1, 0, false, kNoResources)) {
        ASSERT_EQ(p.replaced_pieces.size(), 1U);
        EXPECT_EQ(p.replaced_pieces[0], std::make_pair(p.replaced, p.replacement));
        ReferenceRepairPlan ordered;
        ordered.disassembly = p.disassembly;
        ordered.replaced = p.replaced;
        ordered.replacement = p.replacement;
        ordered.reassembly = p.reassembly;
        EXPECT_EQ(general_form(ordered).disassembly_tree, p.disassembly_tree);
        EXPECT_EQ(ordered, p);
        EXPECT_FALSE(ordered < p);
        EXPECT_FALSE(p < ordered);
        // The chain in another order is another plan.
        if (p.disassembly.size() == 2) {
            ReferenceRepairPlan swapped = ordered;
            std::swap(swapped.disassembly[0], swapped.disassembly[1]);
            EXPECT_NE(swapped, p);
        }
    }
    const std::vector<ReferenceRepairPlan> plans = repair_plans(m, 1, 0, false, kNoResources);
    // Sorted by the general form first: the tree whose first hyperarc splits {p0 p1}.
    EXPECT_EQ(plan_label(m, plans[0]),
              "disassembly {p0 p1}->{p0}+{p1}; {p0 p1 p2}->{p0 p1}+{p2}; replace {p1} by spare_part; "
              "reassembly {p0 p1}->{p0}+{p1}; {p0 p1 p2}->{p0 p1}+{p2}");
    EXPECT_EQ(tips_of(plans[0].disassembly_tree, 0b111), (std::vector<Mask>{0b001, 0b010, 0b100}));
    EXPECT_EQ(tips_of(Tree{}, 0b111), (std::vector<Mask>{0b111}));
}

// --- §12 hand-worked repairs (physical_repair_*) ------------------------------------------------

// A housing H, a seal S (consumable) and a lid L in a chain H - S - L, with `more` keys.
Model sealed(const std::string& more) {
    return parse(R"({"parts": [{"id": "H"}, {"id": "S", "consumable": true}, {"id": "L"}],
                     "contacts": [{"parts": ["H", "S"]}, {"parts": ["S", "L"]}])" + more + "}");
}

constexpr Mask kH = 0b001, kS = 0b010, kL = 0b100;

TEST(ReferencePhysicalRepair, PartialTrees) {
    // P(S) = 1 + sum over the tasks (a, b) of S of P(a) P(b): chain of 3: 1 + 2 + 2; complete
    // products of 3 and 4 parts: 1 + 3·2 = 7 and 1 + 4·7 + 3·2·2 = 41.
    EXPECT_EQ(partial_trees(chain(3), Mode::disassembly, kNoResources).size(), 5U);
    EXPECT_EQ(partial_trees(complete(3), Mode::disassembly, kNoResources).size(), 7U);
    EXPECT_EQ(partial_trees(complete(4), Mode::disassembly, kNoResources).size(), 41U);
    const std::vector<Tree> trees = partial_trees(chain(2), Mode::disassembly, kNoResources);
    EXPECT_EQ(trees, (std::vector<Tree>{Tree{}, Tree{{0b11, {0b01, 0b10}}}}));
}

TEST(ReferencePhysicalRepair, DamagedOnThePath) {
    const Model m = sealed("");
    // At the root nothing was separated yet: only the faulty part.
    EXPECT_EQ(damaged_parts(m, kL, 0b111, {}), kL);
    // {H S} after L came off: S was separated from L.
    EXPECT_EQ(damaged_parts(m, kL, kH | kS, {{kL, kH | kS}}), kS);
    // {S L} after H came off: S separated from H; and S alone after that.
    EXPECT_EQ(damaged_parts(m, kL, kS | kL, {{kH, kS | kL}}), kS | kL);
    EXPECT_EQ(damaged_parts(m, kL, kS, {{kH, kS | kL}, {kS, kL}}), kS);
    // A task that separates H from L (not touching each other: no contact) destroys nothing.
    const Model open = parse(R"({"parts": [{"id": "H"}, {"id": "S", "consumable": true}, {"id": "L"}],
                                 "contacts": [{"parts": ["H", "S"]}, {"parts": ["H", "L"]}]})");
    EXPECT_EQ(damaged_parts(open, kL, kH | kS, {{kL, kH | kS}}), 0U);
}

TEST(ReferencePhysicalRepair, ASealConsumedByTheDisassembly) {
    // Replacing L: L comes off {H S}, tearing S from L, and {H S} must be opened; or {S L}
    // comes off H, tearing S from H, and is opened. Both leave H, S, L apart (S and L replaced
    // by spares) and the chain goes back together in 2 ways, each tree with one order.
    const FaultyParts lid{kL};
    RepairCounts c = physical_repair_counts(sealed(R"(, "spares": ["S"])"), lid, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 2);
    EXPECT_EQ(c.plans, 4);
    EXPECT_EQ(c.sequences, 4);
    const std::vector<ReferenceRepairPlan> plans = physical_repair_plans(sealed(R"(, "spares": ["S"])"), lid, 0, false, kNoResources);
    ASSERT_EQ(plans.size(), 4U);
    for (const ReferenceRepairPlan& p : plans) {
        EXPECT_EQ(p.replaced_pieces, (std::vector<std::pair<Mask, ReplacementKind>>{{kS, ReplacementKind::spare_part},
                                                                                   {kL, ReplacementKind::spare_part}}));
        EXPECT_EQ(p.disassembly_tree.size(), 2U);
    }
    // Sorted by tree: first the one that opens {H S}, then the one that opens {S L}.
    EXPECT_EQ(plans[0].disassembly_tree, (Tree{{0b111, {kH | kS, kL}}, {kH | kS, {kH, kS}}}));
    EXPECT_EQ(plans[3].disassembly_tree, (Tree{{0b111, {kH, kS | kL}}, {kS | kL, {kS, kL}}}));
    // No spare seal: the same two disassembly trees, no plan; a spare from the command line
    // (extra) or a stock entry gives them back; a stock of 0 does not.
    c = physical_repair_counts(sealed(""), lid, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 2);
    EXPECT_EQ(c.plans, 0);
    EXPECT_EQ(physical_repair_counts(sealed(""), lid, kS, false, kNoResources).plans, 4);
    EXPECT_EQ(physical_repair_counts(sealed(R"(, "stock": {"S": 1})"), lid, 0, false, kNoResources).plans, 4);
    EXPECT_EQ(physical_repair_counts(sealed(R"(, "stock": {"S": 0})"), lid, 0, false, kNoResources).plans, 0);
    // The seal itself faulty: it draws nothing (H off {S L}, or L off {H S}, then the seal
    // taken out: 2 trees, 2 reassemblies each).
    c = physical_repair_counts(sealed(R"(, "stock": {"S": 0})"), FaultyParts{kS}, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 2);
    EXPECT_EQ(c.plans, 4);
}

TEST(ReferencePhysicalRepair, ASealLeftWithWhatItTouchesIsKept) {
    // H - S - L - X, X faulty. Taking X off {H S L} keeps the seal whole (1 plan). Taking
    // {L X} off {H S} tears S from L: {H S} is opened (S replaced) and {L X} too; the two
    // tasks after the first come in 2 orders; 5 reassembly trees of the chain of 4, 6 orders.
    // Taking H off {S L X} tears S from H: then {S}+{L X} or {S L}+{X}, each opened on.
    const std::string parts = R"({"parts": [{"id": "H"}, {"id": "S", "consumable": true}, {"id": "L"}, {"id": "X"}],
        "contacts": [{"parts": ["H", "S"]}, {"parts": ["S", "L"]}, {"parts": ["L", "X"]}])";
    const Model spared = parse(parts + R"(, "stock": {"S": 1}})");
    RepairCounts c = physical_repair_counts(spared, FaultyParts{0b1000}, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 4);
    EXPECT_EQ(c.plans, 1 + 5 + 5 + 5);
    EXPECT_EQ(c.sequences, 1 + 2 * 6 + 6 + 6);
    const Model none = parse(parts + "}");
    c = physical_repair_counts(none, FaultyParts{0b1000}, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 4);
    EXPECT_EQ(c.plans, 1);
    EXPECT_EQ(c.sequences, 1);
}

TEST(ReferencePhysicalRepair, TwoSealsOfOneType) {
    // S1 - L - S2, L faulty: every disassembly destroys both seals (2 trees of 2 tasks, all
    // three parts apart, 2 reassembly trees). Both draw from the type's entry unless one has
    // an entry of its own id.
    const auto seals = [&](const std::string& stock) {
        return parse(R"({"parts": [{"id": "S1", "type": "seal", "consumable": true}, {"id": "L"},
                                   {"id": "S2", "type": "seal", "consumable": true}],
                         "contacts": [{"parts": ["S1", "L"]}, {"parts": ["L", "S2"]}], "stock": )" + stock + "}");
    };
    const FaultyParts lid{0b010};
    EXPECT_EQ(physical_repair_counts(seals(R"({"seal": 2})"), lid, 0, false, kNoResources).plans, 4);
    EXPECT_EQ(physical_repair_counts(seals(R"({"seal": 2})"), lid, 0, false, kNoResources).sequences, 4);
    RepairCounts c = physical_repair_counts(seals(R"({"seal": 1})"), lid, 0, false, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 2);
    EXPECT_EQ(c.plans, 0);
    EXPECT_EQ(physical_repair_counts(seals(R"({"seal": 1, "S2": 1})"), lid, 0, false, kNoResources).plans, 4);
    // ...and an entry of its own id is used even when it holds none (the type's is not tried).
    EXPECT_EQ(physical_repair_counts(seals(R"({"seal": 2, "S2": 0})"), lid, 0, false, kNoResources).plans, 0);
    // One seal from the command line: the other alone draws from the type.
    EXPECT_EQ(physical_repair_counts(seals(R"({"seal": 1})"), lid, 0b100, false, kNoResources).plans, 4);
    const Model m = seals(R"({"seal": 1, "S2": 1})");
    const auto entry = [&](PartIndex p) -> std::string {
        const auto k = part_stock_entry(m, p);
        return k ? m.stock[*k].name : "none";
    };
    EXPECT_EQ(entry(0), "seal");
    EXPECT_EQ(entry(1), "none");
    EXPECT_EQ(entry(2), "S2");
    // The faulty part draws from no entry: S1 faulty with no seal in stock. S1 off {L S2}
    // leaves S2 with L (1 plan); {S1 L} off S2 destroys S2, which has its own spare, and
    // everything comes apart (2 reassemblies): 3.
    EXPECT_EQ(physical_repair_counts(seals(R"({"seal": 0, "S2": 1})"), FaultyParts{0b001}, 0, false, kNoResources).plans,
              3);
    EXPECT_EQ(physical_repair_counts(seals(R"({"seal": 0, "S2": 0})"), FaultyParts{0b001}, 0, false, kNoResources).plans,
              1);
}

TEST(ReferencePhysicalRepair, SingleUseAttachments) {
    const auto riveted = [&](const std::string& more) {
        return parse(R"({"parts": [{"id": "H"}, {"id": "L"}, {"id": "C"}],
                         "contacts": [{"parts": ["H", "L"]}, {"parts": ["H", "C"]}],
                         "attachments": [{"id": "rivets", "type": "rivet", "parts": ["H", "L"], "single_use": true}])" +
                     more + "}");
    };
    // H touches L and C; the rivets hold H and L. Replacing L releases them in every plan: L
    // off {H C} (1 reassembly), or C off {H L} and L off H (all apart: the star at H, 2).
    const FaultyParts lid{0b010};
    EXPECT_EQ(physical_repair_counts(riveted(R"(, "stock": {"rivet": 1})"), lid, 0, false, kNoResources).plans, 3);
    EXPECT_EQ(physical_repair_counts(riveted(R"(, "stock": {"rivet": 0})"), lid, 0, false, kNoResources).plans, 0);
    EXPECT_EQ(physical_repair_counts(riveted(R"(, "stock": {"rivet": 0})"), lid, 0, false, kNoResources).disassembly_trees,
              2);
    // The stock does not name the type: nothing is drawn.
    EXPECT_EQ(physical_repair_counts(riveted(""), lid, 0, false, kNoResources).plans, 3);
    // Replacing C: C off {H L} keeps the rivets whole (1 plan); L off {H C} first releases
    // them (a disassembly tree, but no plan with none on hand).
    EXPECT_EQ(physical_repair_counts(riveted(R"(, "stock": {"rivet": 0})"), FaultyParts{0b100}, 0, false, kNoResources)
                  .disassembly_trees,
              2);
    EXPECT_EQ(physical_repair_counts(riveted(R"(, "stock": {"rivet": 0})"), FaultyParts{0b100}, 0, false, kNoResources).plans,
              1);
    EXPECT_EQ(attachment_stock_entry(riveted(R"(, "stock": {"rivet": 0})"), 0), std::optional<std::size_t>(0));
    EXPECT_EQ(attachment_stock_entry(riveted(""), 0), std::nullopt);
}

TEST(ReferencePhysicalRepair, OptionalModuleGoals) {
    // The complete product of 3, p0 faulty, p1 spared from the command line. With mandatory
    // module goals (repair_counts): 3 trees, 7 plans. Optional: {p0 p1} may also be opened,
    // root -> {p0 p1}+{p2} -> {p0}+{p1}, one more tree with 3 reassemblies: 4, 10, 10.
    const Model m = complete(3);
    const RepairCounts c = physical_repair_counts(m, FaultyParts{0b001}, 0b010, true, kNoResources);
    EXPECT_EQ(c.disassembly_trees, 4);
    EXPECT_EQ(c.plans, 10);
    EXPECT_EQ(c.sequences, 10);
    // A spare module draws nothing, rebuilding draws every part but the faulty and the extra.
    const Model module = parse(model_json(3, {{0, 1}, {0, 2}, {1, 2}}, R"(, "stock": {"p1": 0}, "spare_modules": [["p0", "p1"]])"));
    const std::vector<ReferenceRepairPlan> plans = physical_repair_plans(module, FaultyParts{0b001}, 0, true, kNoResources);
    std::size_t swapped = 0;
    for (const ReferenceRepairPlan& p : plans)
        for (const auto& [piece, kind] : p.replaced_pieces) {
            EXPECT_NE(kind, ReplacementKind::rebuilt);  // p1 has none on hand
            swapped += kind == ReplacementKind::spare_module;
        }
    EXPECT_EQ(swapped, 1U);
    // Stocking more spares never removes a plan (DESIGN §4 as changed).
    const Model more = parse(model_json(3, {{0, 1}, {0, 2}, {1, 2}}, R"(, "stock": {"p1": 1}, "spare_modules": [["p0", "p1"]])"));
    const std::vector<ReferenceRepairPlan> with = physical_repair_plans(more, FaultyParts{0b001}, 0, true, kNoResources);
    EXPECT_TRUE(std::includes(with.begin(), with.end(), plans.begin(), plans.end()));
    EXPECT_GT(with.size(), plans.size());
}

TEST(ReferencePhysicalRepair, AgreesWithTheGeneralRepairWithoutSection12) {
    // Random products without types, stock limits, consumables or single-use attachments: the
    // literal enumeration (every partial tree, filtered) gives what SOLVE-ASSEMBLY with the goal
    // sets (and optional goals, with --modules) gives.
    RandomModelOptions o;
    o.max_parts = 5;
    std::size_t more_with_modules = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        const Model m = parse(random_model_json(seed, o));
        SCOPED_TRACE("seed " + std::to_string(seed));
        for (PartIndex f = 0; f < m.parts.size(); ++f) {
            const FaultyParts faulty{part_bit(f) | (f % 2 ? part_bit(0) : 0)};
            const RepairCounts general = repair_counts(m, faulty, 0, false, m.resources);
            const RepairCounts physical = physical_repair_counts(m, faulty, 0, false, m.resources);
            EXPECT_EQ(physical.disassembly_trees, general.disassembly_trees);
            EXPECT_EQ(physical.plans, general.plans);
            EXPECT_EQ(physical.sequences, general.sequences);
            if (general.plans > 2000) continue;
            std::vector<ReferenceRepairPlan> g = repair_plans(m, faulty, 0, false, m.resources);
            for (ReferenceRepairPlan& p : g) p = ReferenceRepairPlan{{}, 0, ReplacementKind::spare_part, p.reassembly, p.disassembly_tree, p.replaced_pieces};
            std::sort(g.begin(), g.end());
            EXPECT_EQ(physical_repair_plans(m, faulty, 0, false, m.resources), g);
            std::vector<ReferenceRepairPlan> gm = repair_plans(m, faulty, 0, true, m.resources);
            for (ReferenceRepairPlan& p : gm) p = ReferenceRepairPlan{{}, 0, ReplacementKind::spare_part, p.reassembly, p.disassembly_tree, p.replaced_pieces};
            std::sort(gm.begin(), gm.end());
            const std::vector<ReferenceRepairPlan> pm = physical_repair_plans(m, faulty, 0, true, m.resources);
            EXPECT_EQ(pm, gm);
            more_with_modules += pm.size() > g.size();
        }
    }
    EXPECT_GT(more_with_modules, 10U);  // modules mattered in many cases
}

// --- random models --------------------------------------------------------------------------------

TEST(ReferenceRandom, DeterministicAndLoadable) {
    EXPECT_EQ(random_model_json(7), random_model_json(7));
    std::set<std::string> distinct;
    for (std::uint64_t seed = 0; seed < 50; ++seed) distinct.insert(random_model_json(seed));
    EXPECT_GT(distinct.size(), 45U);
    std::size_t with_plan = 0;
    std::size_t without_plan = 0;
    for (std::uint64_t seed = 0; seed < 200; ++seed) {
        const std::string text = random_model_json(seed);
        Model m;
        ASSERT_NO_THROW(m = parse(text)) << text;
        ASSERT_GE(m.parts.size(), 2U);
        ASSERT_LE(m.parts.size(), 7U);
        for (const PartSet& u : m.unstable) {
            EXPECT_GE(u.size(), 2U);
            EXPECT_LT(u.size(), m.parts.size());
        }
        (full_counts(m, Mode::assembly, m.resources).trees > 0 ? with_plan : without_plan)++;
    }
    EXPECT_GT(with_plan, 70U);
    EXPECT_GT(without_plan, 5U);
}

TEST(ReferenceRandom, ListsAgreeWithCounts) {
    // Many small models, and a few of six parts (their repairs run to 10^5 plans).
    for (const auto& [max_parts, seeds] : {std::pair<std::size_t, std::uint64_t>{5, 80}, {6, 12}}) {
        RandomModelOptions o;
        o.max_parts = max_parts;
        for (std::uint64_t seed = 0; seed < seeds; ++seed) {
            const Model m = parse(random_model_json(seed, o));
            SCOPED_TRACE("max_parts " + std::to_string(max_parts) + " seed " + std::to_string(seed));
            check_lists(m, m.resources, true, seed % 2 == 0);
            check_lists(m, kNoResources, false, false);
        }
    }
}

}  // namespace
}  // namespace aoplan::reference
