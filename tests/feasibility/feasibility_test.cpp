// DESIGN §3 on hand-worked products: which splits are tasks, and the reasons given when not.

#include <gtest/gtest.h>

#include "aoplan/feasibility/feasibility.hpp"
#include "support/loaded.hpp"
#include "support/products.hpp"

namespace aoplan {
namespace {

using testing::parts;

// A peg in a blind hole of a block, and a cap over the peg, screwed to the block.
const char* const peg = R"({
  "parts": [{"id": "block"}, {"id": "peg"}, {"id": "cap"}],
  "contacts": [{"parts": ["peg", "block"], "free": ["+z"]},
               {"parts": ["cap", "block"], "free": ["+z"]},
               {"parts": ["cap", "peg"], "free": ["+z", "+x", "-x", "+y", "-y"]}],
  "attachments": [{"id": "screw", "type": "screw", "parts": ["cap", "block"],
                   "requires": {"disassembly": {"torque": 3, "tools": ["t10"]}, "assembly": {"torque": 4, "tools": ["t10"]}}}]
})";

TEST(Feasibility, ComponentsOfASet) {
    const testing::Loaded chain(testing::chain_product(6));
    PartSet gaps = PartSet::first(6);
    gaps.erase(2);
    gaps.erase(4);
    EXPECT_EQ(chain.feasibility.components(gaps), 3u);  // p0-p1, p3, p5
    EXPECT_EQ(chain.feasibility.components(PartSet::first(6)), 1u);
    EXPECT_EQ(chain.feasibility.components(PartSet{}), 0u);
    const testing::Loaded star(testing::star_product(7));
    EXPECT_EQ(star.feasibility.components(PartSet::first(7) - PartSet::single(0)), 6u);  // the leaves, without the hub
}

TEST(Feasibility, DirectionalBlocking) {
    const testing::Loaded p(peg);
    const Model& m = p.model;
    const PartSet block = parts(m, {"block"}), pegp = parts(m, {"peg"}), cap = parts(m, {"cap"});
    // The peg leaves the block only along +z, but the cap is over it.
    EXPECT_EQ(p.feasibility.free_directions(pegp, block), std::vector<DirectionIndex>{*m.find_direction("+z")});
    EXPECT_TRUE(p.feasibility.free_directions(pegp, block | cap).empty());
    EXPECT_EQ(p.feasibility.judge(pegp, block | cap, Mode::disassembly).kind, VerdictKind::blocked);
    // Cap off first, then the peg.
    EXPECT_TRUE(p.feasibility.is_task(cap, block | pegp, Mode::disassembly));
    EXPECT_TRUE(p.feasibility.is_task(pegp, block, Mode::disassembly));
    // The block moving -z leaves peg and cap: the same split seen from the other side.
    EXPECT_EQ(p.feasibility.free_directions(block, pegp | cap), std::vector<DirectionIndex>{*m.find_direction("-z")});
    const std::string why = p.feasibility.explain(pegp, block | cap, Mode::disassembly);
    EXPECT_NE(why.find("peg hits cap along +z"), std::string::npos) << why;
}

TEST(Feasibility, ResourcesPerModeAndTheUnionRule) {
    const testing::Loaded p(peg, Resources{{"t10"}, {{"torque", 3.5}}});
    const Model& m = p.model;
    const PartSet cap = parts(m, {"cap"}), rest = parts(m, {"block", "peg"});
    EXPECT_TRUE(p.feasibility.is_task(cap, rest, Mode::disassembly));  // 3 <= 3.5
    const Verdict v = p.feasibility.judge(cap, rest, Mode::assembly);  // 4 > 3.5
    EXPECT_EQ(v.kind, VerdictKind::resources);
    EXPECT_EQ(m.attachments[v.attachment].id, "screw");
    EXPECT_NE(p.feasibility.explain(cap, rest, Mode::assembly).find("fasten screw, which needs torque 4 > 3.5 available"),
              std::string::npos);
    const TaskDetails d = p.feasibility.details(cap, rest, Mode::assembly);
    EXPECT_EQ(d.moving, cap);
    EXPECT_EQ(d.directions, std::vector<DirectionIndex>{*m.find_direction("-z")});  // approaches from above
    EXPECT_EQ(d.requirement.quantities.at("torque"), 4.0);

    const testing::Loaded no_tool(peg, Resources{{}, {{"torque", 10}}});
    EXPECT_EQ(no_tool.feasibility.judge(cap, rest, Mode::disassembly).kind, VerdictKind::resources);
    const testing::Loaded no_torque(peg, Resources{{"t10"}, {}});  // a quantity not named does not fit
    EXPECT_FALSE(no_torque.feasibility.is_task(cap, rest, Mode::disassembly));
}

TEST(Feasibility, AnnotationsPermanenceAndStability) {
    const testing::Loaded p(R"({
      "parts": [{"id": "a"}, {"id": "b"}, {"id": "c"}],
      "contacts": [{"parts": ["a", "b"], "free": []}, {"parts": ["b", "c"]}],
      "attachments": [{"id": "glue", "parts": ["b", "c"], "permanent": true}],
      "tasks": [{"split": [["a"], ["b", "c"]], "feasible": true, "requires": {"disassembly": {"force": 9}}},
                {"split": [["a", "b"], ["c"]], "feasible": false}],
      "unstable": [["a", "b"]],
      "resources": {"force": 5}
    })");
    const Model& m = p.model;
    const PartSet a = parts(m, {"a"}), b = parts(m, {"b"}), c = parts(m, {"c"});
    // Declared feasible against the geometry, but its own requirement does not fit.
    EXPECT_EQ(p.feasibility.judge(a, b | c, Mode::disassembly).kind, VerdictKind::resources);
    EXPECT_TRUE(p.feasibility.is_task(a, b | c, Mode::assembly));
    EXPECT_TRUE(p.feasibility.details(a, b | c, Mode::assembly).declared_feasible);
    EXPECT_EQ(p.feasibility.judge(a | b, c, Mode::assembly).kind, VerdictKind::annotated_infeasible);
    EXPECT_EQ(p.feasibility.judge(b, c, Mode::disassembly).kind, VerdictKind::permanent);
    EXPECT_TRUE(p.feasibility.is_task(b, c, Mode::assembly));
    EXPECT_FALSE(p.feasibility.admissible(a | b));       // listed unstable
    EXPECT_FALSE(p.feasibility.admissible(a | c));       // not connected
    EXPECT_TRUE(p.feasibility.admissible(a | b | c));
    EXPECT_TRUE(p.feasibility.admissible(a));
}

TEST(Feasibility, AttachmentsConnectAllTheirParts) {
    const testing::Loaded p(R"({"parts": [{"id": "a"}, {"id": "b"}, {"id": "c"}],
        "attachments": [{"id": "rod", "parts": ["a", "b", "c"]}]})");
    EXPECT_TRUE(p.feasibility.connected(parts(p.model, {"a", "c"})));
    EXPECT_EQ(p.feasibility.crossing_attachments(parts(p.model, {"a"}), parts(p.model, {"c"})).size(), 1u);
}

}  // namespace
}  // namespace aoplan
