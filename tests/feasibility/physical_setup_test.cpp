// DESIGN §11 and §12 on hand-worked products: which splits stability, the fixture and covers
// allow, the reasons given when they do not, and spares drawn from a limited stock.

#include <set>

#include <gtest/gtest.h>

#include "aoplan/repair/replace_part.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "support/loaded.hpp"

namespace aoplan {
namespace {

using testing::parts;

// Three blocks stacked in the corner of an L-shaped bracket on the fixture, gravity -z: b1 on
// the bracket's floor, b2 on b1, b3 on b2, all three against its wall (on their -x side). A
// block can leave the one below it upwards or sideways, and the wall only along +x or up; the
// wall connects every block to the bracket but holds none of them up.
const char* const stack = R"({
  "gravity": "-z", "fixture": "W",
  "parts": [{"id": "W", "name": "bracket"}, {"id": "b1"}, {"id": "b2"}, {"id": "b3"}],
  "contacts": [{"parts": ["b1", "W"], "free": ["+z", "+x", "+y", "-y"]},
               {"parts": ["b2", "W"], "free": ["+z", "-z", "+x", "+y", "-y"]},
               {"parts": ["b3", "W"], "free": ["+z", "-z", "+x", "+y", "-y"]},
               {"parts": ["b2", "b1"], "free": ["+z", "+x", "-x", "+y", "-y"]},
               {"parts": ["b3", "b2"], "free": ["+z", "+x", "-x", "+y", "-y"]}]
})";

TEST(PhysicalSetup, AStackOfBlocksComesOffFromTheTop) {
    const testing::Loaded l(stack);
    const Model& m = l.model;
    const Feasibility& f = l.feasibility;
    const auto W = parts(m, {"W"}), b1 = parts(m, {"b1"}), b2 = parts(m, {"b2"}), b3 = parts(m, {"b3"});
    // From the top: b3 alone, b2 with b3, or the whole stack.
    EXPECT_TRUE(f.is_task(b3, W | b1 | b2, Mode::disassembly));
    EXPECT_TRUE(f.is_task(b2 | b3, W | b1, Mode::disassembly));
    EXPECT_TRUE(f.is_task(b1 | b2 | b3, W, Mode::disassembly));
    // Sliding a lower block out sideways is free geometrically, but drops what stood on it.
    EXPECT_EQ(f.judge(b2, W | b1 | b3, Mode::disassembly).kind, VerdictKind::unstable);
    EXPECT_EQ(f.explain(b2, W | b1 | b3, Mode::disassembly), "{b3} would fall out of {W b1 b3}");
    EXPECT_EQ(f.explain(b1, W | b2 | b3, Mode::disassembly), "{b2 b3} would fall out of {W b2 b3}");
    EXPECT_EQ(f.explain(b1 | b2, W | b3, Mode::assembly), "{b3} would fall out of {W b3}");
    // The bracket is clamped: the stack is lifted off it, though it is the larger side.
    const TaskDetails lifted = f.details(W, b1 | b2 | b3, Mode::disassembly);
    EXPECT_EQ(lifted.moving, b1 | b2 | b3);
    EXPECT_TRUE(lifted.on_fixture);
    EXPECT_TRUE(f.stable(b1 | b2 | b3));  // off the fixture it stands on b1
    EXPECT_FALSE(f.stable(W | b2));
    // Without gravity, each of those is a task.
    Model plain = m;
    plain.gravity.reset();
    const Feasibility g(plain, std::nullopt);
    EXPECT_TRUE(g.is_task(b2, W | b1 | b3, Mode::disassembly));
    EXPECT_TRUE(g.is_task(b1, W | b2 | b3, Mode::disassembly));
    EXPECT_TRUE(g.stable(W | b2));
}

TEST(PhysicalSetup, StackCountsAgainstAHandCount) {
    // Disassembly: root -> {W b1 b2}+{b3}, {W b1}+{b2 b3}, {W}+{b1 b2 b3}; {W b1 b2} ->
    // {W b1}+{b2}, {W}+{b1 b2}; {W b1} -> {W}+{b1}; {b1 b2 b3} -> {b1}+{b2 b3}, {b1 b2}+{b3};
    // {b2 b3} and {b1 b2} split once. Nodes: those 6 and the 4 parts; hyperarcs 3+2+1+2+1+1;
    // trees t(root) = t(W b1 b2) + t(W b1) t(b2 b3) + t(b1 b2 b3) = 2 + 1 + 2.
    const testing::Loaded l(stack);
    const GraphCounts c = count_full_graph(l.feasibility, Mode::disassembly);
    EXPECT_EQ(c.nodes, 10u);
    EXPECT_EQ(c.hyperarcs, 10u);
    EXPECT_EQ(c.trees, 5);
}

// A cover plate on top of a frame on the fixture, and a tray hanging under the frame, held
// only by its screws; gravity -z.
const char* const hanging = R"({
  "gravity": "-z", "fixture": "frame",
  "parts": [{"id": "frame"}, {"id": "tray"}, {"id": "plate"}],
  "contacts": [{"parts": ["tray", "frame"], "free": ["-z"]},
               {"parts": ["plate", "frame"], "free": ["+z"]}],
  "attachments": [{"id": "screws-tray", "type": "screw", "parts": ["tray", "frame"]}]
})";

TEST(PhysicalSetup, APartHangsOnItsAttachment) {
    const testing::Loaded l(hanging);
    const Model& m = l.model;
    const auto frame = parts(m, {"frame"}), tray = parts(m, {"tray"}), plate = parts(m, {"plate"});
    // The screws hold the tray up: {frame tray} is stable, so the plate may come off first.
    EXPECT_TRUE(l.feasibility.stable(frame | tray));
    EXPECT_TRUE(l.feasibility.is_task(plate, frame | tray, Mode::disassembly));
    EXPECT_TRUE(l.feasibility.is_task(tray, frame | plate, Mode::disassembly));
    // Without the screws the tray would drop out of the frame.
    Model loose = m;
    loose.attachments.clear();
    const Feasibility f(loose, std::nullopt);
    EXPECT_FALSE(f.stable(frame | tray));
    EXPECT_EQ(f.explain(plate, frame | tray, Mode::disassembly), "{tray} would fall out of {frame tray}");
    // ...and the product itself is not stable: `check` warns.
    EXPECT_EQ(f.falling(loose.all_parts()), tray);
}

// A laptop fan screwed to the base, under a keyboard deck screwed to the base.
const char* const covered = R"({
  "gravity": "-z", "fixture": "base",
  "parts": [{"id": "base"}, {"id": "fan"}, {"id": "keyboard"}],
  "contacts": [{"parts": ["fan", "base"], "free": ["+z"]},
               {"parts": ["keyboard", "base"], "free": ["+z"]},
               {"parts": ["keyboard", "fan"], "free": ["+z", "+x", "-x", "+y", "-y"]}],
  "attachments": [{"id": "screws-fan", "type": "screw", "parts": ["fan", "base"], "covered_by": ["keyboard"]},
                  {"id": "screws-keyboard", "type": "screw", "parts": ["keyboard", "base"]}]
})";

TEST(PhysicalSetup, ACoveredFastenerWaitsForItsCover) {
    const testing::Loaded l(covered);
    const Model& m = l.model;
    const Feasibility& f = l.feasibility;
    const auto base = parts(m, {"base"}), fan = parts(m, {"fan"}), keyboard = parts(m, {"keyboard"});
    // Lifting fan and keyboard together must undo screws-fan through the keyboard.
    EXPECT_EQ(f.judge(fan | keyboard, base, Mode::disassembly).kind, VerdictKind::covered);
    EXPECT_EQ(f.explain(fan | keyboard, base, Mode::disassembly), "it must release screws-fan, which is covered by keyboard");
    EXPECT_EQ(f.explain(fan | keyboard, base, Mode::assembly), "it must fasten screws-fan, which is covered by keyboard");
    // The keyboard first, then the fan; and back in the opposite order.
    EXPECT_TRUE(f.is_task(keyboard, base | fan, Mode::disassembly));
    EXPECT_TRUE(f.is_task(fan, base, Mode::disassembly));
    EXPECT_TRUE(f.is_task(fan, base, Mode::assembly));
    // The only disassembly: keyboard, then fan (one tree); without the cover, also both at once.
    EXPECT_EQ(count_full_graph(f, Mode::disassembly).trees, 1);
    Model open = m;
    open.attachments[0].covered_by = PartSet{};
    EXPECT_EQ(count_full_graph(Feasibility(open, std::nullopt), Mode::disassembly).trees, 2);
}

// A lamp and two cells of one type, every pair touching and nothing blocked (the complete
// product of three parts), with spares of the cell type.
std::string lamp(const std::string& stock) {
    return R"({"parts": [{"id": "lamp"}, {"id": "c1", "type": "AA-cell"}, {"id": "c2", "type": "AA-cell"}],
               "contacts": [{"parts": ["lamp", "c1"]}, {"parts": ["lamp", "c2"]}, {"parts": ["c1", "c2"]}],
               "spares": ["AA-cell"])" +
           stock + "}";
}

TEST(PhysicalSetup, TwoCellsOfOneTypeWithOneSpare) {
    // Every part is spared (the faulty lamp, and the cells by type), so with modules every piece
    // holding the lamp may be rebuilt from spares or opened further. Disassembly trees: the
    // empty one; {lamp} | {c1 c2}; {c2} off, then {lamp c1} kept or split; the same with c1: 6.
    // Plans: the whole product rebuilt (3 reassembly trees of its single parts); {c1 c2} put
    // back on the new lamp (1); 3 for each of the other four: 16, each of one order.
    const testing::Loaded two(lamp(R"(, "stock": {"AA-cell": 2})"));
    const PartSet lamp_part = PartSet::single(*two.model.find_part("lamp"));
    ReplacePart with_two(two.feasibility, repair_of(lamp_part, true));
    const RepairCounts c = with_two.count();
    EXPECT_EQ(c.disassembly_trees, 6);
    EXPECT_EQ(c.plans, 16);
    EXPECT_EQ(c.sequences, 16);
    // One spare cell (no stock: one per entry of spares) cannot rebuild the whole product,
    // which takes both cells from stock: 3 plans fewer.
    const testing::Loaded one(lamp(""));
    ReplacePart with_one(one.feasibility, repair_of(lamp_part, true));
    EXPECT_EQ(with_one.count().disassembly_trees, 6);
    EXPECT_EQ(with_one.count().plans, 13);
    // A faulty cell never draws from stock: replacing c1 without modules is DESIGN §8's repair
    // of the complete three-part product, 3 trees, 7 plans.
    ReplacePart cell(one.feasibility, repair_of(PartSet::single(*one.model.find_part("c1"))));
    EXPECT_EQ(cell.count().disassembly_trees, 3);
    EXPECT_EQ(cell.count().plans, 7);
}

TEST(PhysicalSetup, TwoConsumedCellsNeedTwoSpares) {
    // Two cells clipped to a lamp, each touching only the lamp and destroyed when taken off it
    // (consumable, of one type). Replacing the lamp takes both off: two cells from stock.
    const auto clipped = [](const std::string& count) {
        return R"({"parts": [{"id": "lamp"}, {"id": "c1", "type": "AA-cell", "consumable": true},
                             {"id": "c2", "type": "AA-cell", "consumable": true}],
                   "contacts": [{"parts": ["lamp", "c1"]}, {"parts": ["lamp", "c2"]}],
                   "stock": {"AA-cell": )" +
               count + "}}";
    };
    const testing::Loaded two(clipped("2"));
    const PartSet lamp_part = PartSet::single(0);
    // Disassembly: c1 then c2 or c2 then c1 off the lamp ({c1 c2} is no subassembly): 2 trees,
    // each leaving three single parts that go back in 2 ways (the star's reassembly orders).
    ReplacePart enough(two.feasibility, repair_of(lamp_part));
    const RepairCounts c = enough.count();
    EXPECT_EQ(c.disassembly_trees, 2);
    EXPECT_EQ(c.plans, 4);
    const testing::Loaded one(clipped("1"));
    ReplacePart short_of_one(one.feasibility, repair_of(lamp_part));
    EXPECT_EQ(short_of_one.count().plans, 0);
    EXPECT_EQ(short_of_one.why_no_plan(),
              "lamp can be freed, but replacing c2, replacing c1 needs 2 of AA-cell, and the stock holds 1\n");
    EXPECT_FALSE(short_of_one.next_plan().has_value());
}

// A housing, a lid (faulty) and the seal between them: H - S - L. Separating the seal from
// either part destroys it.
std::string sealed(const std::string& spares) {
    return R"({"parts": [{"id": "H"}, {"id": "S", "consumable": true}, {"id": "L"}],
               "contacts": [{"parts": ["H", "S"]}, {"parts": ["S", "L"]}])" +
           spares + "}";
}

TEST(PhysicalSetup, ASealIsConsumedByTheDisassemblyThatFreesIt) {
    // Replacing L: either L comes off {H S}, tearing S from L, so {H S} must be opened to take
    // S out; or {S L} comes off H, tearing S from H, and is opened. Both leave H, S and L
    // apart, and the chain H-S-L goes back together in 2 ways: 2 disassembly trees, 4 plans,
    // each with one order of each tree.
    const testing::Loaded l(sealed(R"(, "spares": ["S"])"));
    const PartSet L = PartSet::single(*l.model.find_part("L")), S = PartSet::single(*l.model.find_part("S"));
    ReplacePart repair(l.feasibility, repair_of(L));
    const RepairCounts c = repair.count();
    EXPECT_EQ(c.disassembly_trees, 2);
    EXPECT_EQ(c.plans, 4);
    EXPECT_EQ(c.sequences, 4);
    std::size_t listed = 0;
    while (auto plan = repair.next_plan()) {
        ++listed;
        EXPECT_EQ(plan->disassembly.size(), 2u);
        ASSERT_EQ(plan->replacements.size(), 2u);  // L and the seal, each by its spare
        std::set<PartSet> replaced;
        for (const Replacement& r : plan->replacements) {
            EXPECT_EQ(r.kind, ReplacementKind::spare_part);
            replaced.insert(r.piece);
        }
        EXPECT_EQ(replaced, (std::set<PartSet>{L, S}));
    }
    EXPECT_EQ(listed, 4u);
    // A seal like any other part: the chain's repair of an end, 2 trees, 3 plans.
    const testing::Loaded plain(R"({"parts": [{"id": "H"}, {"id": "S"}, {"id": "L"}],
                                    "contacts": [{"parts": ["H", "S"]}, {"parts": ["S", "L"]}]})");
    ReplacePart again(plain.feasibility, repair_of(L));
    EXPECT_EQ(again.count().plans, 3);
    // Without a spare seal no plan exists, and the reason says so.
    const testing::Loaded none(sealed(""));
    ReplacePart stuck(none.feasibility, repair_of(L));
    EXPECT_EQ(stuck.count().plans, 0);
    EXPECT_EQ(stuck.why_no_plan(), "L can be freed, but {S} must be replaced (the disassembly destroys it) and there is no spare for it\n");
}

TEST(PhysicalSetup, SingleUseAttachmentsDrawFromStock) {
    const auto riveted = [](const std::string& stock) {
        return R"({"parts": [{"id": "H"}, {"id": "L"}], "contacts": [{"parts": ["H", "L"]}],
                   "attachments": [{"id": "rivets", "type": "rivet", "parts": ["H", "L"], "single_use": true}],
                   "stock": {"rivet": )" +
               stock + "}}";
    };
    const testing::Loaded one(riveted("1"));
    const PartSet L = PartSet::single(1);
    ReplacePart with_rivet(one.feasibility, repair_of(L));
    EXPECT_EQ(with_rivet.count().plans, 1);
    const testing::Loaded none(riveted("0"));
    ReplacePart without(none.feasibility, repair_of(L));
    EXPECT_EQ(without.count().plans, 0);
    EXPECT_EQ(without.why_no_plan(), "L can be freed, but making rivets again needs 1 of rivet, and the stock holds 0\n");
}

TEST(PhysicalSetup, StockNamesKindsAndCounts) {
    const testing::Loaded l(lamp(R"(, "stock": {"AA-cell": 2, "lamp": 0})"));
    ASSERT_EQ(l.model.stock.size(), 2u);
    EXPECT_EQ(l.model.stock_of(*l.model.find_part("c2")), 0u);
    EXPECT_EQ(l.model.stock_of(*l.model.find_part("lamp")), 1u);
    // None on hand: the lamp is not spared, the cells are.
    EXPECT_EQ(l.model.spares, parts(l.model, {"c1", "c2"}));
}

}  // namespace
}  // namespace aoplan
