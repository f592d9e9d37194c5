// The engine against the brute-force reference (tests/reference/), on hundreds of small random
// products: graph sizes, tree and sequence counts, repair counts, and for small cases the
// enumerated plans themselves, compared as sets (so every listed plan is valid, none is
// repeated, and none is missing).

#include <algorithm>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "aoplan/search/tree_counter.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_model.hpp"
#include "support/loaded.hpp"
#include "support/reference_forms.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

namespace ref = reference;

constexpr std::uint64_t kProducts = testing::scaled(400);
constexpr std::size_t kMaxListed = 3000;  // compare plan lists only when the reference has at most this many
// The reference counts repair plans by listing them, which takes seconds for the few products
// with a million plans; those are compared only when they have few disassembly trees (the
// closed-form tests cover large counts).
constexpr std::size_t kMaxReferenceDisassemblyTrees = 250;

using testing::kind_of;
using testing::tree_of;

ref::ReferenceRepairPlan reference_form(const RepairPlan& plan) {
    ref::ReferenceRepairPlan r;
    for (std::size_t k = 0; k < plan.disassembly.size(); ++k)
        r.disassembly.emplace_back(ref::to_mask(plan.disassembly[k].node), ref::to_mask(plan.removed[k]));
    r.replaced = ref::to_mask(plan.replacements.at(0).piece);
    r.replacement = kind_of(plan.replacements.at(0).kind);
    r.reassembly = tree_of(plan.reassembly);
    return r;
}

// Each order the engine gives must respect its tree: in disassembly a task after the task that
// made its subassembly, in assembly after the tasks that made both its inputs.
void expect_valid_order(const std::vector<TaskStep>& steps, Mode mode, ref::Mask root) {
    if (mode == Mode::disassembly) {
        std::set<ref::Mask> available{root};
        for (const TaskStep& s : steps) {
            EXPECT_EQ(available.erase(ref::to_mask(s.node)), 1u) << "split before it was made";
            available.insert(ref::to_mask(s.details.moving));
            available.insert(ref::to_mask(s.details.fixed));
        }
        return;
    }
    std::map<ref::Mask, std::size_t> made_at;  // inputs no task makes are tips, at hand from the start
    for (std::size_t k = 0; k < steps.size(); ++k) made_at[ref::to_mask(steps[k].node)] = k;
    for (std::size_t k = 0; k < steps.size(); ++k)
        for (const PartSet* input : {&steps[k].details.moving, &steps[k].details.fixed}) {
            auto it = made_at.find(ref::to_mask(*input));
            if (it != made_at.end()) {
                EXPECT_LT(it->second, k) << "joined before it was made";
            }
        }
    EXPECT_TRUE(steps.empty() || ref::to_mask(steps.back().node) == root) << "the last task must make the product";
}

using Engine = testing::Loaded;  // the model and its feasibility, with the model's resources

// DESIGN §11 on: gravity on most products (a fixture on most of those), covers on some
// attachments; more contacts with `free` lists, so that parts rest on each other.
ref::RandomModelOptions physical() {
    ref::RandomModelOptions o;
    o.gravity_probability = 0.85;
    o.cover_probability = 0.3;
    o.free_probability = 0.75;
    return o;
}

// Full-graph counts and trees over `products` random products made with `options`; returns how
// many had plans in either mode (a count of two per product at most). `changed_by_setup`
// counts the products and modes whose graph DESIGN §11 changes (gravity and covers dropped,
// the reference counts other nodes or hyperarcs), so a test can check that the comparison
// exercised them.
std::size_t compare_full_graphs(const ref::RandomModelOptions& options, std::uint64_t products,
                                std::size_t* changed_by_setup = nullptr) {
    std::size_t with_plans = 0;
    for (std::uint64_t seed = 0; seed < products; ++seed) {
        const std::string text = ref::random_model_json(seed, options);
        const Engine e(text);
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            SCOPED_TRACE(::testing::Message() << "seed " << seed << " " << to_string(mode) << "\n" << text);
            AndOrGraph graph(e.feasibility, mode);
            graph.expand_all();
            SinglePartGoals goals;
            SearchSpace space(graph, goals);
            const TreeCounts counts = TreeCounter(space).count(graph.root());
            const ref::GraphCounts expected = ref::full_counts(e.model, mode, e.model.resources);
            if (changed_by_setup) {
                Model plain = e.model;
                plain.gravity.reset();
                for (Attachment& a : plain.attachments) a.covered_by = PartSet{};
                const ref::GraphCounts before = ref::full_counts(plain, mode, plain.resources);
                *changed_by_setup += before.nodes != expected.nodes || before.hyperarcs != expected.hyperarcs ? 1 : 0;
            }
            EXPECT_EQ(graph.node_count(), expected.nodes);
            EXPECT_EQ(graph.hyperarc_count(), expected.hyperarcs);
            EXPECT_EQ(counts.trees, expected.trees);
            EXPECT_EQ(counts.sequences, expected.sequences);
            // The counting pass (words, no graph stored) must agree too.
            const GraphCounts pass = count_full_graph(e.feasibility, mode);
            EXPECT_EQ(pass.nodes, expected.nodes);
            EXPECT_EQ(pass.hyperarcs, expected.hyperarcs);
            EXPECT_EQ(pass.trees, expected.trees);
            if (::testing::Test::HasFailure()) return with_plans;
            with_plans += counts.trees > 0 ? 1 : 0;

            if (expected.trees > kMaxListed) continue;
            AndOrGraph lazy(e.feasibility, mode);  // enumeration on a graph expanded only on demand
            SearchSpace lazy_space(lazy, goals);
            TreeEnumerator trees(lazy_space, lazy.root());
            std::vector<ref::Tree> listed;
            while (auto t = trees.next()) {
                const std::vector<TaskStep> steps = task_steps(*t, lazy);
                expect_valid_order(steps, mode, ref::whole_product(e.model));
                listed.push_back(tree_of(steps));
            }
            std::sort(listed.begin(), listed.end());
            EXPECT_EQ(listed, ref::full_trees(e.model, mode, e.model.resources));
            if (::testing::Test::HasFailure()) return with_plans;
        }
    }
    return with_plans;
}

TEST(EngineVsReference, FullGraphCountsAndTrees) {
    // The comparison means something only if many products have plans.
    EXPECT_GT(compare_full_graphs({}, kProducts), kProducts / 2);
}

TEST(EngineVsReference, FullGraphCountsAndTreesUnderGravity) {
    std::size_t changed = 0;
    EXPECT_GT(compare_full_graphs(physical(), kProducts, &changed), kProducts / 2);
    EXPECT_GT(changed, kProducts / 2);  // of 2 × kProducts graphs
}

struct RepairComparison {
    std::size_t with_plans = 0, compared_lists = 0, cases = 0, compared_counts = 0;
};

RepairComparison compare_repairs(const ref::RandomModelOptions& options, std::uint64_t products) {
    RepairComparison r;
    auto& [with_plans, compared_lists, cases, compared_counts] = r;
    for (std::uint64_t seed = 0; seed < products; ++seed) {
        const std::string text = ref::random_model_json(seed, options);
        const Engine e(text);
        const std::size_t n = e.model.part_count();
        for (PartIndex part = 0; part < n; ++part) {
            for (bool modules : {false, true}) {
                // Every third case also spares one more part from the command line.
                const ref::Mask extra = (seed + part) % 3 == 0 ? ref::part_bit((part + 1) % n) : 0;
                SCOPED_TRACE(::testing::Message() << "seed " << seed << " part p" << part << (modules ? " --modules" : "")
                                                << " extra " << extra << "\n" << text);
                RepairRequest request;
                request.faulty = PartSet::single(part);
                request.use_modules = modules;
                if (extra) request.extra_spares.insert((part + 1) % n);
                ++cases;
                if (ref::disassembly_trees(e.model, part, extra, modules, e.model.resources).size() >
                    kMaxReferenceDisassemblyTrees)
                    continue;
                ++compared_counts;
                ReplacePart engine(e.feasibility, request);
                const RepairCounts got = engine.count();
                const ref::RepairCounts expected = ref::repair_counts(e.model, part, extra, modules, e.model.resources);
                EXPECT_EQ(got.disassembly_trees, expected.disassembly_trees);
                EXPECT_EQ(got.plans, expected.plans);
                EXPECT_EQ(got.sequences, expected.sequences);
                if (::testing::Test::HasFailure()) return r;
                with_plans += got.plans > 0 ? 1 : 0;

                if (expected.plans > kMaxListed) continue;
                ++compared_lists;
                std::vector<ref::ReferenceRepairPlan> listed;
                while (auto plan = engine.next_plan()) {
                    expect_valid_order(plan->disassembly, Mode::disassembly, ref::whole_product(e.model));
                    expect_valid_order(plan->reassembly, Mode::assembly, ref::whole_product(e.model));
                    listed.push_back(reference_form(*plan));
                }
                std::sort(listed.begin(), listed.end());
                EXPECT_EQ(listed, ref::repair_plans(e.model, part, extra, modules, e.model.resources));
                if (got.plans == 0) {
                    EXPECT_FALSE(engine.why_no_plan().empty());
                }
                if (::testing::Test::HasFailure()) return r;
            }
        }
    }
    return r;
}

TEST(EngineVsReference, RepairCountsAndPlans) {
    const RepairComparison r = compare_repairs({}, kProducts);
    EXPECT_GT(r.with_plans, kProducts);
    EXPECT_GT(r.compared_lists, kProducts);
    // Optional module goals give some products more disassembly trees than the reference lists.
    EXPECT_GT(r.compared_counts, r.cases * 3 / 4);
}

TEST(EngineVsReference, RepairCountsAndPlansUnderGravity) {
    const RepairComparison r = compare_repairs(physical(), kProducts);
    EXPECT_GT(r.with_plans, kProducts);
    EXPECT_GT(r.compared_lists, kProducts);
    // Optional module goals give some products more disassembly trees than the reference lists.
    EXPECT_GT(r.compared_counts, r.cases * 3 / 4);
}

// Several faulty parts (the generalisation in docs/REPAIR.md): counts and plans, in the
// reference's general form (disassembly tree, replaced pieces, reassembly tree).
std::size_t compare_several_faulty(const ref::RandomModelOptions& options, std::uint64_t products) {
    std::size_t compared = 0;
    for (std::uint64_t seed = 0; seed < products; ++seed) {
        const std::string text = ref::random_model_json(seed, options);
        const Engine e(text);
        const std::size_t n = e.model.part_count();
        if (n < 3) continue;
        for (PartIndex second = 1; second < n; second += 2) {
            const PartSet faulty = PartSet::single(0) | PartSet::single(second);
            const ref::FaultyParts mask{ref::to_mask(faulty)};
            for (bool modules : {false, true}) {
                SCOPED_TRACE(::testing::Message() << "seed " << seed << " parts p0 p" << second << (modules ? " --modules" : "")
                                                << "\n" << text);
                if (ref::disassembly_trees(e.model, mask, 0, modules, e.model.resources).size() >
                    kMaxReferenceDisassemblyTrees)
                    continue;
                ReplacePart engine(e.feasibility, repair_of(faulty, modules));
                const RepairCounts got = engine.count();
                const ref::RepairCounts expected = ref::repair_counts(e.model, mask, 0, modules, e.model.resources);
                EXPECT_EQ(got.disassembly_trees, expected.disassembly_trees);
                EXPECT_EQ(got.plans, expected.plans);
                EXPECT_EQ(got.sequences, expected.sequences);
                if (::testing::Test::HasFailure()) return compared;
                if (expected.plans > kMaxListed) continue;
                std::vector<ref::ReferenceRepairPlan> listed;
                while (auto plan = engine.next_plan()) {
                    ref::ReferenceRepairPlan r = testing::general_form_of(*plan);
                    if (plan->replacements.size() == 1) {  // one piece to replace: the reference's ordered form too
                        for (std::size_t k = 0; k < plan->disassembly.size(); ++k)
                            r.disassembly.emplace_back(ref::to_mask(plan->disassembly[k].node), ref::to_mask(plan->removed[k]));
                        r.replaced = r.replaced_pieces[0].first;
                        r.replacement = r.replaced_pieces[0].second;
                    }
                    listed.push_back(std::move(r));
                }
                std::sort(listed.begin(), listed.end());
                EXPECT_EQ(listed, ref::repair_plans(e.model, mask, 0, modules, e.model.resources));
                if (::testing::Test::HasFailure()) return compared;
                ++compared;
            }
        }
    }
    return compared;
}

TEST(EngineVsReference, SeveralFaultyParts) { EXPECT_GT(compare_several_faulty({}, kProducts / 2), kProducts / 2); }

TEST(EngineVsReference, SeveralFaultyPartsUnderGravity) {
    EXPECT_GT(compare_several_faulty(physical(), kProducts / 2), kProducts / 2);
}

}  // namespace
}  // namespace aoplan
