// REPLACE-PART counts against the known answers of DESIGN §8, and the satellite example's
// outcomes worked out by hand in examples/README.md.

#include <set>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "aoplan/io/model_loader.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

using testing::Loaded;

RepairCounts repair(const Loaded& p, const std::string& part, bool modules = false) {
    ReplacePart r(p.feasibility, repair_of(PartSet::single(*p.model.find_part(part)), modules));
    return r.count();
}

TEST(ReplacePart, CompleteProductMatchesKnownCounts) {
    const long trees[] = {1, 3, 13, 75, 541};
    const long plans[] = {1, 7, 109, 3103, 140941};
    const long sequences[] = {1, 7, 127, 5011, 369991};
    for (std::size_t n = 2; n <= 6; ++n) {
        SCOPED_TRACE(n);
        const Loaded p(testing::complete_product(n));
        for (std::size_t part = 0; part < n; part += n - 1) {  // first and last: all parts are alike
            const RepairCounts c = repair(p, fmt::format("p{}", part));  // not "p" + to_string: GCC 12's false -Wrestrict
            EXPECT_EQ(c.disassembly_trees, trees[n - 2]);
            EXPECT_EQ(c.plans, plans[n - 2]);
            EXPECT_EQ(c.sequences, sequences[n - 2]);
        }
    }
}

TEST(ReplacePart, FourPartProductOfThePaper) {
    const Loaded p(testing::four_part_product());
    // a and d are alike, and so are b and c (swap them: the contacts and annotations map onto
    // themselves), so the paper's two answers cover all four parts.
    for (const char* part : {"a", "d"}) {
        const RepairCounts c = repair(p, part);
        EXPECT_EQ(c.disassembly_trees, 6) << part;
        EXPECT_EQ(c.plans, 23) << part;
        EXPECT_EQ(c.sequences, 27) << part;
    }
    for (const char* part : {"b", "c"}) {
        const RepairCounts c = repair(p, part);
        EXPECT_EQ(c.disassembly_trees, 8) << part;
        EXPECT_EQ(c.plans, 40) << part;
        EXPECT_EQ(c.sequences, 48) << part;
    }
}

TEST(ReplacePart, StreamedPlansAreDistinctAndAsManyAsCounted) {
    const Loaded p(testing::complete_product(5));
    ReplacePart r(p.feasibility, repair_of(PartSet::single(2), false));
    std::set<std::string> seen;
    std::size_t n = 0;
    while (auto plan = r.next_plan()) {
        ++n;
        std::string key;
        for (const auto& t : plan->disassembly) key += p.model.label(t.details.moving) + "|";
        key += "/";
        for (const auto& t : plan->reassembly) key += p.model.label(t.node) + "<" + p.model.label(t.details.moving) + "|";
        // Reassembly orders are one valid order of the tree; the tree is the set of its tasks.
        EXPECT_TRUE(seen.insert(key).second) << key;
        ASSERT_EQ(plan->replacements.size(), 1u);
        EXPECT_EQ(plan->replacements[0].piece, PartSet::single(2));
    }
    EXPECT_EQ(n, 3103u);
}

// A leaf of a star (hub p0, leaves p1..p{n-1}): the other leaves come off one at a time, k of
// them in any order, and then the hub with the leaves still on it lifts off p1 in one task. The
// bench is then p1, the k leaves and the hub piece, which go back as a star of k + 2 pieces:
// (k + 1)! trees, each with one order. So, with m = n - 2 other leaves,
//   disassembly trees = sum over k of m!/(m-k)!,  plans = sequences = sum over k of C(m,k) k! (k+1)!.
// For 12 parts that is 9,864,101 disassembly trees, counted over 1,024 benches.
// The benches are counted on the settings' threads, which the calling thread starts only once
// it has counted for a millisecond with benches left: this count has
// thousands of benches and takes milliseconds, so 2 and 3 threads share them.
TEST(ReplacePart, StarLeafCountedOverBenches) {
    for (std::size_t threads : {1, 2, 3}) {
        SCOPED_TRACE(threads);
        const std::size_t n = 12, m = n - 2;
        Loaded p(testing::star_product(n));
        GraphSettings settings;
        settings.threads = threads;
        p.feasibility.set_graph_settings(settings);
        auto factorial = [](std::size_t k) {
            Count f;
            mpz_fac_ui(f.get_mpz_t(), k);
            return f;
        };
        Count trees = 0, plans = 0;
        for (std::size_t k = 0; k <= m; ++k) {
            trees += factorial(m) / factorial(m - k);
            Count choose;
            mpz_bin_uiui(choose.get_mpz_t(), m, k);
            plans += choose * factorial(k) * factorial(k + 1);
        }
        const RepairCounts c = repair(p, "p1");
        EXPECT_EQ(c.disassembly_trees, trees);
        EXPECT_EQ(c.disassembly_trees, 9864101);
        EXPECT_EQ(c.plans, plans);
        EXPECT_EQ(c.sequences, plans);
    }
}

TEST(ReplacePart, SatelliteOutcomesWorkedOutByHand) {
    const Model model = load_model(testing::examples_dir() + "/satellite.json");
    const Feasibility f(model, model.resources);
    auto count = [&](const char* part, bool modules) {
        ReplacePart r(f, repair_of(PartSet::single(*model.find_part(part)), modules));
        return r.count();
    };
    const RepairCounts m = count("M", false);
    EXPECT_EQ(m.disassembly_trees, 2);
    EXPECT_EQ(m.plans, 3);
    EXPECT_EQ(count("A", false).plans, 0);  // the antenna clamp needs more torque than the robot has
    const RepairCounts a = count("A", true);
    EXPECT_EQ(a.disassembly_trees, 1);
    EXPECT_EQ(a.plans, 1);

    ReplacePart swap(f, repair_of(PartSet::single(*model.find_part("A")), true));
    auto plan = swap.next_plan();
    ASSERT_TRUE(plan);
    ASSERT_EQ(plan->replacements.size(), 1u);
    EXPECT_EQ(plan->replacements[0].kind, ReplacementKind::spare_module);
    EXPECT_EQ(model.label(plan->replacements[0].piece), "P A");

    const Resources weak = load_resources(testing::examples_dir() + "/satellite-weak-robot.json");
    const Feasibility weak_f(model, weak);
    ReplacePart none(weak_f, repair_of(PartSet::single(*model.find_part("M")), false));
    EXPECT_EQ(none.count().plans, 0);
    const std::string why = none.why_no_plan();
    EXPECT_NE(why.find("bolts-M"), std::string::npos) << why;
    EXPECT_NE(why.find("torque"), std::string::npos) << why;
}

TEST(ReplacePart, ModulesMayStopAtSparedSubassemblies) {
    // Chain p0-p1-p2, all spared, with modules: every piece holding p1 may be swapped whole
    // (rebuilt from spares) or opened further (DESIGN §4). Disassembly trees: the empty one
    // (R the product); {p0} off, then {p1 p2} kept or split; {p2} off, then {p0 p1} kept or
    // split: 1 + 2 + 2 = 5. Every one of them ends with p0, p1 and p2 apart on the bench
    // (rebuilt pieces go back as their single parts), and the chain goes back together in 2
    // ways of one order each: 10 plans, 10 sequences.
    const Loaded p(testing::contact_product(3, {{0, 1}, {1, 2}}, R"(, "spares": ["p0", "p1", "p2"])"));
    const RepairCounts c = repair(p, "p1", true);
    EXPECT_EQ(c.disassembly_trees, 5);
    EXPECT_EQ(c.plans, 10);
    EXPECT_EQ(c.sequences, 10);
}

}  // namespace
}  // namespace aoplan
