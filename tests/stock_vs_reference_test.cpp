// The engine against the brute-force reference on DESIGN §12: part types, spares naming types,
// a limited stock, consumable parts destroyed by the disassembly that separates them, and
// single-use attachments drawn from stock when made again. Hundreds of small random products
// (at most 6 parts), one faulty part and pairs of them: the counts, and the listed plans
// compared as sets in the reference's general form (disassembly tree, replaced pieces,
// reassembly tree). The reference (physical_repair_*) enumerates every partial disassembly
// tree and keeps those the rules allow, computing what is destroyed from the tasks of each
// path; the engine computes it from the piece alone (docs/DECISIONS.md).

#include <algorithm>
#include <cstdlib>
#include <iostream>
#include <iterator>
#include <map>
#include <optional>
#include <set>

#include <gtest/gtest.h>

#include "aoplan/feasibility/pieces.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/goal_set.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/io/model_loader.hpp"
#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/tree_enumerator.hpp"
#include "reference/brute_force.hpp"
#include "reference/random_model.hpp"
#include "support/loaded.hpp"
#include "support/reference_forms.hpp"
#include "support/scale.hpp"

namespace aoplan {
namespace {

namespace ref = reference;

constexpr std::uint64_t kProducts = testing::scaled(300);
constexpr std::size_t kMaxListed = 2000;  // compare plan lists only when the reference has at most this many
constexpr std::size_t kMaxReferenceDisassemblyTrees = 250;

using testing::kind_of;
using testing::tree_of;

// Each disassembly order the engine gives splits only pieces already made, starting from the
// product; each reassembly order joins pieces already made, ending with the product.
void expect_valid_orders(const RepairPlan& plan, ref::Mask root) {
    std::set<ref::Mask> available{root};
    for (const TaskStep& s : plan.disassembly) {
        EXPECT_EQ(available.erase(ref::to_mask(s.node)), 1u) << "split before it was made";
        available.insert(ref::to_mask(s.details.moving));
        available.insert(ref::to_mask(s.details.fixed));
    }
    std::map<ref::Mask, std::size_t> made_at;
    for (std::size_t k = 0; k < plan.reassembly.size(); ++k) made_at[ref::to_mask(plan.reassembly[k].node)] = k;
    for (std::size_t k = 0; k < plan.reassembly.size(); ++k)
        for (const PartSet* input : {&plan.reassembly[k].details.moving, &plan.reassembly[k].details.fixed}) {
            auto it = made_at.find(ref::to_mask(*input));
            if (it != made_at.end()) {
                EXPECT_LT(it->second, k) << "joined before it was made";
            }
        }
    EXPECT_TRUE(plan.reassembly.empty() || ref::to_mask(plan.reassembly.back().node) == root);
}

using Engine = testing::Loaded;  // the model and its feasibility, with the model's resources

// DESIGN §12 on most products; more spares than the default, so that destroyed consumables
// often have one.
ref::RandomModelOptions stocked() {
    ref::RandomModelOptions o;
    o.max_parts = 6;
    o.spare_probability = 0.5;
    o.part_type_probability = 0.6;
    o.type_spare_probability = 0.7;
    o.consumable_probability = 0.85;
    o.two_consumables_probability = 0.7;
    o.single_use_probability = 0.5;
    o.stock_probability = 0.75;
    return o;
}

// The model with every stock entry counting `count` (the spared parts stay the same).
Model with_stock(Model m, std::size_t count) {
    for (StockItem& item : m.stock) item.count = count;
    return m;
}

struct StockComparison {
    std::size_t cases = 0;            // faulty sets tried
    std::size_t compared_counts = 0;  // ... whose counts were compared
    std::size_t compared_lists = 0;   // ... whose plan lists were compared
    std::size_t with_plans = 0;
    std::size_t consumable_replaced = 0;  // listed cases where some plan replaces a piece without a faulty part
    std::size_t consumables_matter = 0;   // the counts differ with the consumable flags dropped
    std::size_t stock_removed = 0;        // fewer plans than with a large stock
    std::size_t single_use_drawn = 0;     // the counts differ with the single-use flags dropped
    std::size_t typed_draws = 0;          // listed cases where a replaced part draws from its type's entry
};

// One faulty set: compares the engine with the reference, and records what the case exercised.
void compare_case(const Engine& e, const std::string& text, PartSet faulty, PartSet extra, bool modules,
                  StockComparison& r) {
    const ref::FaultyParts mask{ref::to_mask(faulty)};
    const ref::Mask extra_mask = ref::to_mask(extra);
    SCOPED_TRACE(::testing::Message() << "faulty {" << e.model.label(faulty) << "} extra {" << e.model.label(extra) << "}"
                                      << (modules ? " --modules" : "") << "\n"
                                      << text);
    ++r.cases;
    const std::size_t trees = ref::physical_disassembly_trees(e.model, mask, extra_mask, modules, e.model.resources).size();
    if (trees > kMaxReferenceDisassemblyTrees) return;
    ++r.compared_counts;
    ReplacePart engine(e.feasibility, repair_of(faulty, modules, extra));
    const RepairCounts got = engine.count();
    const ref::RepairCounts expected = ref::physical_repair_counts(e.model, mask, extra_mask, modules, e.model.resources);
    EXPECT_EQ(got.disassembly_trees, expected.disassembly_trees);
    EXPECT_EQ(got.plans, expected.plans);
    EXPECT_EQ(got.sequences, expected.sequences);
    EXPECT_EQ(expected.disassembly_trees, trees);
    if (::testing::Test::HasFailure()) return;
    r.with_plans += got.plans > 0 ? 1 : 0;

    // What the case exercised, by the reference with one §12 feature taken away.
    if (!e.model.stock.empty() &&
        ref::physical_repair_counts(with_stock(e.model, 1000), mask, extra_mask, modules, e.model.resources).plans >
            expected.plans)
        ++r.stock_removed;
    if (std::any_of(e.model.parts.begin(), e.model.parts.end(), [](const Part& p) { return p.consumable; })) {
        Model plain = e.model;
        for (Part& p : plain.parts) p.consumable = false;
        const ref::RepairCounts without = ref::physical_repair_counts(plain, mask, extra_mask, modules, plain.resources);
        r.consumables_matter += without.plans != expected.plans || without.disassembly_trees != expected.disassembly_trees;
    }
    if (std::any_of(e.model.attachments.begin(), e.model.attachments.end(), [](const Attachment& a) { return a.single_use; })) {
        Model plain = e.model;
        for (Attachment& a : plain.attachments) a.single_use = false;
        r.single_use_drawn += ref::physical_repair_counts(plain, mask, extra_mask, modules, plain.resources).plans != expected.plans;
    }

    if (expected.plans > kMaxListed) return;
    ++r.compared_lists;
    const ref::Mask root = ref::whole_product(e.model);
    std::vector<ref::ReferenceRepairPlan> listed;
    while (auto plan = engine.next_plan()) {
        expect_valid_orders(*plan, root);
        listed.push_back(testing::general_form_of(*plan));
    }
    std::sort(listed.begin(), listed.end());
    const std::vector<ref::ReferenceRepairPlan> reference = ref::physical_repair_plans(e.model, mask, extra_mask, modules, e.model.resources);
    EXPECT_EQ(listed.size(), reference.size());
    EXPECT_EQ(listed, reference);
    if (listed != reference) {
        // The first difference, readably.
        std::vector<ref::ReferenceRepairPlan> missing, extra_plans;
        std::set_difference(reference.begin(), reference.end(), listed.begin(), listed.end(), std::back_inserter(missing));
        std::set_difference(listed.begin(), listed.end(), reference.begin(), reference.end(), std::back_inserter(extra_plans));
        if (!missing.empty()) ADD_FAILURE() << "the engine misses " << ref::plan_label(e.model, missing.front());
        if (!extra_plans.empty()) ADD_FAILURE() << "the engine adds " << ref::plan_label(e.model, extra_plans.front());
    }
    if (got.plans == 0) {
        EXPECT_FALSE(engine.why_no_plan().empty());
    }
    bool consumable = false, typed = false;
    for (const ref::ReferenceRepairPlan& p : reference)
        for (const auto& [piece, kind] : p.replaced_pieces) {
            consumable = consumable || (piece & mask.parts) == 0;
            if (kind == ref::ReplacementKind::spare_module) continue;
            for (PartIndex i = 0; i < e.model.part_count(); ++i) {
                if (((piece >> i) & 1U) == 0 || faulty.contains(i) || extra.contains(i)) continue;
                const auto k = ref::part_stock_entry(e.model, i);
                typed = typed || (k && e.model.stock[*k].kind == StockKind::part_type);
            }
        }
    r.consumable_replaced += consumable;
    r.typed_draws += typed;
}

// Every single faulty part and about a third of the pairs, on `products` random products; every
// third case also spares a part from the command line (a consumable when there is one), which
// then draws nothing from the stock.
StockComparison compare_stock(std::uint64_t products, bool modules) {
    StockComparison r;
    const ref::RandomModelOptions options = stocked();
    for (std::uint64_t seed = 0; seed < products; ++seed) {
        const std::string text = ref::random_model_json(seed, options);
        const Engine e(text);
        SCOPED_TRACE(::testing::Message() << "seed " << seed);
        const std::size_t n = e.model.part_count();
        std::vector<PartSet> faulty_sets;
        for (PartIndex p = 0; p < n; ++p) faulty_sets.push_back(PartSet::single(p));
        for (PartIndex p = 0; p < n; ++p)
            for (PartIndex q = p + 1; q < n; ++q)
                if ((p + q + seed) % 3 == 0) faulty_sets.push_back(PartSet::single(p) | PartSet::single(q));
        std::size_t k = 0;
        for (const PartSet& faulty : faulty_sets) {
            PartSet extra;
            if ((seed + k++) % 3 == 0) {
                std::optional<PartIndex> pick;
                for (PartIndex p = 0; p < n && !pick; ++p)
                    if (e.model.parts[p].consumable && !faulty.contains(p)) pick = p;
                if (!pick) pick = (faulty.lowest() + 1) % n;
                if (!faulty.contains(*pick)) extra.insert(*pick);
            }
            compare_case(e, text, faulty, extra, modules, r);
            if (::testing::Test::HasFailure()) return r;
        }
    }
    return r;
}

// The comparison ran to its end and exercised what it is about. With --modules the optional
// goals give more disassembly trees, so fewer cases are small enough to compare.
void expect_exercised(const StockComparison& r, bool modules) {
    if (::testing::Test::HasFailure()) return;  // stopped at a difference
    std::cout << "cases " << r.cases << ", counts compared " << r.compared_counts << ", lists " << r.compared_lists
              << ", with plans " << r.with_plans << ", consumable replaced " << r.consumable_replaced
              << ", consumables matter " << r.consumables_matter << ", stock removed plans " << r.stock_removed
              << ", single use drawn " << r.single_use_drawn << ", drawn by type " << r.typed_draws << "\n";
    EXPECT_GT(r.compared_counts, r.cases * (modules ? 8 : 9) / 10);
    EXPECT_GT(r.compared_lists, r.cases * (modules ? 7 : 8) / 10);
    EXPECT_GT(r.with_plans, r.cases / 3);
    // Of some 1,800 cases: about 290, 670, 130, 90 and 70 in the release run (with --modules,
    // by the reference: 330, 610, 200, 80, 160).
    EXPECT_GT(r.consumable_replaced, r.cases / 8);
    EXPECT_GT(r.consumables_matter, r.cases / 4);
    EXPECT_GT(r.stock_removed, r.cases / 20);
    EXPECT_GT(r.single_use_drawn, r.cases / 50);
    EXPECT_GT(r.typed_draws, r.cases / 40);
}

TEST(StockVsReference, CountsAndPlans) { expect_exercised(compare_stock(kProducts, false), false); }

// DESIGN §4 as changed: with --modules, a spared piece or a spare module holding a damaged part
// may be swapped or taken further apart.
TEST(StockVsReference, CountsAndPlansOptionalModuleGoals) { expect_exercised(compare_stock(kProducts, true), true); }

// Listing the plans goes on past a disassembly tree that leaves no replacement choice within
// the stock. H - S - L - X, the seal S consumable with none on hand, X faulty: taking X off
// {H S L} keeps the seal (1 plan); the three other disassembly trees tear it and give none
// (counted: 4 disassembly trees, 1 plan). The seal between H and L, L faulty: no plan at all,
// the listing just ends.
TEST(StockListing, PastADisassemblyWithoutAChoice) {
    const std::string four = R"({"parts": [{"id": "H"}, {"id": "S", "consumable": true}, {"id": "L"}, {"id": "X"}],
        "contacts": [{"parts": ["H", "S"]}, {"parts": ["S", "L"]}, {"parts": ["L", "X"]}], "stock": {"S": 0}})";
    const std::string three = R"({"parts": [{"id": "H"}, {"id": "S", "consumable": true}, {"id": "L"}],
        "contacts": [{"parts": ["H", "S"]}, {"parts": ["S", "L"]}]})";
    const Engine e(four);
    ReplacePart engine(e.feasibility, repair_of(PartSet::single(3)));
    const RepairCounts c = engine.count();
    EXPECT_EQ(c.disassembly_trees, 4);
    EXPECT_EQ(c.plans, 1);
    EXPECT_EQ(ref::physical_repair_counts(e.model, ref::FaultyParts{0b1000}, 0, false, std::nullopt).plans, 1);
    std::size_t listed = 0;
    while (auto plan = engine.next_plan()) ++listed;
    EXPECT_EQ(listed, 1u);
    const Engine none(three);
    ReplacePart stuck(none.feasibility, repair_of(PartSet::single(2)));
    EXPECT_FALSE(stuck.next_plan().has_value());
}

TEST(StockVsReference, RandomModelsLoadAndUseEveryKey) {
    // The options produce loadable models using every §12 key, and the loader's spared parts
    // are those a stock entry counting more than 0 names (by id or type: docs/DECISIONS.md).
    std::size_t typed = 0, type_spares = 0, consumable = 0, single_use = 0, stock = 0;
    for (std::uint64_t seed = 0; seed < kProducts; ++seed) {
        const std::string text = ref::random_model_json(seed, stocked());
        SCOPED_TRACE(text);
        Model m;
        ASSERT_NO_THROW(m = parse_model(text, "random.json"));
        typed += std::any_of(m.parts.begin(), m.parts.end(), [](const Part& p) { return !p.type.empty(); });
        type_spares += std::any_of(m.stock.begin(), m.stock.end(), [](const StockItem& s) { return s.kind == StockKind::part_type; });
        consumable += std::any_of(m.parts.begin(), m.parts.end(), [](const Part& p) { return p.consumable; });
        single_use += std::any_of(m.stock.begin(), m.stock.end(), [](const StockItem& s) { return s.kind == StockKind::attachment_type; });
        stock += text.find("\"stock\"") != std::string::npos;
        for (PartIndex p = 0; p < m.part_count(); ++p) {
            bool named = false;
            for (const StockItem& s : m.stock)
                named = named || (s.count > 0 && ((s.kind == StockKind::part && s.name == m.parts[p].id) ||
                                                  (s.kind == StockKind::part_type && s.name == m.parts[p].type)));
            EXPECT_EQ(m.spares.contains(p), named) << m.parts[p].id;
        }
    }
    EXPECT_GT(typed, kProducts / 2);
    EXPECT_GT(type_spares, kProducts / 5);
    EXPECT_GT(consumable, kProducts * 3 / 4);
    EXPECT_GT(single_use, kProducts / 5);
    EXPECT_GT(stock, kProducts * 2 / 3);
}

TEST(StockVsReference, RandomModelOptionsKeepTheProduct) {
    // The §12 keys come from a generator of their own: without them a seed gives the same
    // product (same parts, contacts, attachments, annotations), and §12 changes no full-plan
    // count (DESIGN §12).
    ref::RandomModelOptions off = stocked();
    off.part_type_probability = off.consumable_probability = off.single_use_probability = off.stock_probability = 0;
    for (std::uint64_t seed = 0; seed < 60; ++seed) {
        const std::string text = ref::random_model_json(seed, stocked());
        const std::string plain_text = ref::random_model_json(seed, off);
        SCOPED_TRACE(text);
        for (const char* key : {"consumable", "single_use", "\"stock\"", "\"type\": \"cell\"", "\"type\": \"seal\""})
            EXPECT_EQ(plain_text.find(key), std::string::npos) << key;
        const Model m = parse_model(text, "random.json");
        const Model plain = parse_model(plain_text, "random.json");
        ASSERT_EQ(m.parts.size(), plain.parts.size());
        ASSERT_EQ(m.contacts.size(), plain.contacts.size());
        ASSERT_EQ(m.attachments.size(), plain.attachments.size());
        ASSERT_EQ(m.tasks.size(), plain.tasks.size());
        EXPECT_EQ(m.spare_modules, plain.spare_modules);
        for (Mode mode : {Mode::assembly, Mode::disassembly}) {
            const ref::GraphCounts a = ref::full_counts(m, mode, m.resources), b = ref::full_counts(plain, mode, plain.resources);
            EXPECT_EQ(a.trees, b.trees);
            EXPECT_EQ(a.sequences, b.sequences);
        }
    }
}

}  // namespace
}  // namespace aoplan
