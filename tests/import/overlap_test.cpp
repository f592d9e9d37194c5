// Overlapping parts: the inside test against box coordinates, the overlap depths of hand-built
// boxes worked out by hand, and the warnings of the import report.

#include <gtest/gtest.h>

#include "aoplan/import/inside_test.hpp"
#include "aoplan/import/mesh_import.hpp"
#include "aoplan/import/surface_distance.hpp"
#include "import/geometry.hpp"

namespace {

using namespace aoplan;
using namespace aoplan::testing;
using Strings = std::vector<std::string>;
using V = Eigen::Vector3d;

bool in_boxes(const std::vector<Box>& boxes, const V& p) {
    for (const Box& b : boxes)
        if ((p.array() > b.lo.array()).all() && (p.array() < b.hi.array()).all()) return true;
    return false;
}

// Every point of a grid (never on a face: the faces are at integers) against the boxes.
TEST(InsideTest, AgreesWithTheBoxesOfAHoledBlock) {
    const std::vector<Box> boxes = holed_block();
    const import::PartMesh block = part("block", boxes);
    const import::InsideTest test(block.mesh);
    std::size_t inside = 0, checked = 0;
    for (int x = -2; x < 32; ++x)
        for (int y = -2; y < 32; ++y)
            for (int z = -2; z < 32; z += 3) {
                const V p(0.05 + 0.1 * x, 0.05 + 0.1 * y, 0.05 + 0.1 * z);
                const bool expected = in_boxes(boxes, p);
                ASSERT_EQ(test.inside(p), expected) << p.transpose();
                inside += expected;
                ++checked;
            }
    EXPECT_GT(inside, checked / 4);  // both answers were asked for
    EXPECT_LT(inside, checked);
}

TEST(InsideTest, DoubleSidedMeshOpenMeshAndClearance) {
    import::TriangleMesh box = import::box_mesh(V(0, 0, 0), V(1, 1, 1));
    const import::InsideTest single(box);
    EXPECT_TRUE(single.inside(V(0.5, 0.5, 0.5)));
    EXPECT_FALSE(single.inside(V(1.5, 0.5, 0.5)));
    EXPECT_FALSE(single.inside(V(1, 0.5, 0.5)));    // on the surface: not inside
    EXPECT_FALSE(single.inside(V(0, 0, 0)));        // a corner
    // Clearance: within 0.2 of the face x = 1 along some ray.
    EXPECT_TRUE(single.inside(V(0.5, 0.5, 0.5), 0.2));
    EXPECT_FALSE(single.inside(V(0.9, 0.5, 0.5), 0.2));
    // Every face a second time, the other way round (as double-sided meshes have them).
    import::TriangleMesh twice = box;
    for (const auto& t : box.triangles) twice.triangles.push_back({t[0], t[2], t[1]});
    const import::InsideTest doubled(twice);
    EXPECT_TRUE(doubled.inside(V(0.5, 0.5, 0.5)));
    EXPECT_TRUE(doubled.inside(V(0.1, 0.8, 0.3)));
    EXPECT_FALSE(doubled.inside(V(1.5, 0.5, 0.5)));
    EXPECT_FALSE(doubled.inside(V(-0.5, 2, 0.5)));
    // Without its +z face the box holds nothing where rays leave through the opening: from its
    // middle, half of them do.
    import::TriangleMesh open = box;
    open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);
    const import::InsideTest opened(open);
    EXPECT_FALSE(opened.inside(V(0.5, 0.5, 0.5)));
    EXPECT_FALSE(opened.inside(V(0.5, 0.5, 0.05)));
}

TEST(DeepOverlaps, BoxSunkIntoAnother) {
    // b's bottom face is 0.2 below a's top face: b's bottom corners are 0.2 inside a, and no
    // point of either surface is deeper inside the other (a's top face inside b is at most
    // 0.25 - 1/6 = 0.083 from b's sides at the centroids tried).
    const std::vector<import::TriangleMesh> meshes = {import::box_mesh(V(0, 0, 0), V(1, 1, 1)),
                                                      import::box_mesh(V(0.25, 0.25, 0.8), V(0.75, 0.75, 1.8))};
    const auto overlaps = import::deep_overlaps(meshes, 0.05);
    ASSERT_EQ(overlaps.size(), 1u);
    EXPECT_EQ(overlaps[0].first, 0u);
    EXPECT_EQ(overlaps[0].second, 1u);
    EXPECT_NEAR(overlaps[0].depth, 0.2, 1e-12);
    EXPECT_NEAR(overlaps[0].point.z(), 0.8, 1e-12);
    // 0.2 is not more than a tolerance of 0.2, nor of 0.25.
    EXPECT_TRUE(import::deep_overlaps(meshes, 0.2).empty());
    EXPECT_TRUE(import::deep_overlaps(meshes, 0.25).empty());
    // Sunk 0.03 only: within a tolerance of 0.05.
    const std::vector<import::TriangleMesh> shallow = {import::box_mesh(V(0, 0, 0), V(1, 1, 1)),
                                                       import::box_mesh(V(0.25, 0.25, 0.97), V(0.75, 0.75, 1.97))};
    EXPECT_TRUE(import::deep_overlaps(shallow, 0.05).empty());
}

TEST(DeepOverlaps, ContainedAndCoincidentParts) {
    // b inside a: no surfaces meet, but the middle (5, 5, 5) is 5 inside a and 1 inside b.
    auto contained = import::deep_overlaps({import::box_mesh(V(0, 0, 0), V(10, 10, 10)), import::box_mesh(V(4, 4, 4), V(6, 6, 6))}, 0.05);
    ASSERT_EQ(contained.size(), 1u);
    EXPECT_NEAR(contained[0].depth, 6, 1e-12);
    EXPECT_TRUE(contained[0].point.isApprox(V(5, 5, 5)));
    // Two copies of one cube in one place: no surface point is inside the other, the middle is
    // 0.5 inside each; a translation of 1 separates them.
    auto twins = import::deep_overlaps({import::box_mesh(V(0, 0, 0), V(1, 1, 1)), import::box_mesh(V(0, 0, 0), V(1, 1, 1))}, 0.05);
    ASSERT_EQ(twins.size(), 1u);
    EXPECT_NEAR(twins[0].depth, 1, 1e-12);
}

TEST(DeepOverlaps, OpenEndsOfATube) {
    // A tube 4 long and 1 wide, open at both ends (no faces at x = 0 and x = 4), as the meshes of
    // LACK's legs are: a box pressed against an open end is not inside it (rays from the box's
    // face leave through the end), but a box in its hollow, from which no ray reaches an end, is
    // (the tube is read as the solid leg it would be with its ends closed).
    import::TriangleMesh tube = import::box_mesh(V(0, 0, 0), V(4, 1, 1));
    tube.triangles.erase(tube.triangles.begin() + 8, tube.triangles.end());
    EXPECT_TRUE(import::deep_overlaps({tube, import::box_mesh(V(-1, 0, 0), V(0, 1, 1))}, 0.05).empty());
    const auto hollow = import::deep_overlaps({tube, import::box_mesh(V(1.5, 0.25, 0.25), V(2.5, 0.75, 0.75))}, 0.05);
    ASSERT_EQ(hollow.size(), 1u);
    // The middle (2, 0.5, 0.5) of both: 0.5 from the tube's walls, 0.25 from the box's faces.
    EXPECT_NEAR(hollow[0].depth, 0.75, 1e-12);
}

TEST(MeshImport, HandBuiltProductsDoNotOverlap) {
    // Touching faces, exact fits and a slight interpenetration (0.01 < the tolerance 0.05).
    for (double fit : {0.0, 0.01, -0.01}) {
        const auto r = import_parts({part("block", holed_block()), part("peg", {{V(1 + fit, 1 + fit, 1 + std::max(fit, 0.0)), V(2 - fit, 2 - fit, 4)}})});
        EXPECT_TRUE(r.report.overlaps.empty()) << fit;
    }
    const std::vector<Box> cabinet = {{V(0, 0, 0), V(4, 3, 0.2)}, {V(0, 0, 1.8), V(4, 3, 2)}, {V(0, 0, 0.2), V(0.2, 3, 1.8)},
                                      {V(0.2, 0, 0.2), V(4, 0.2, 1.8)}, {V(0.2, 2.8, 0.2), V(4, 3, 1.8)}};
    EXPECT_TRUE(import_parts({part("cabinet", cabinet), part("drawer", {{V(0.2, 0.2, 0.2), V(4, 2.8, 1.8)}})}, 0.02).report.overlaps.empty());
    EXPECT_TRUE(import_parts({part("a", {{V(0, 0, 0), V(1, 1, 1)}}), part("b", {{V(1, 1, 0), V(2, 2, 1)}})}).report.overlaps.empty());
}

TEST(MeshImport, OverlapWarningsNameThePairsDeepestFirst) {
    // Four cubes [-s, s]^3, s = 1, 2, 3, 4, all about the origin (as meshes each in its own
    // frame would be): the origin is s_i + s_j inside the pair together, deeper than any
    // surface point (a corner of the smaller is s_j - s_i inside the larger).
    std::vector<import::PartMesh> parts;
    for (int s = 1; s <= 4; ++s) {
        std::string id = "c";  // not "c" + ...: GCC 12 warns wrongly (-Wrestrict) on that
        id += std::to_string(s);
        parts.push_back(part(id, {{V(-s, -s, -s), V(s, s, s)}}));
    }
    const auto r = import_parts(parts);
    EXPECT_EQ(r.report.contacts, 0u);  // no two surfaces come near
    ASSERT_EQ(r.report.overlaps.size(), 6u);
    EXPECT_EQ(import::overlap_warnings(r.report, 3),
              (Strings{"warning: 6 pairs of parts overlap by more than the tolerance 0.05 (meshes not in assembled pose, or at "
                       "different scales?); the blocking computed there is not to be trusted:",
                       "  c3 and c4 overlap by at least 7, at (0, 0, 0)", "  c2 and c4 overlap by at least 6, at (0, 0, 0)",
                       "  c1 and c4 overlap by at least 5, at (0, 0, 0)", "  and 3 more pairs"}));
    // Equal depths keep the pairs' order: c1-c4 before c2-c3; then c1-c3 (4), c1-c2 (3).
    EXPECT_EQ(r.report.overlaps[3].first, "c2");
    EXPECT_EQ(r.report.overlaps[3].second, "c3");
    EXPECT_DOUBLE_EQ(r.report.overlaps[4].depth, 4);
    EXPECT_DOUBLE_EQ(r.report.overlaps[5].depth, 3);
    EXPECT_EQ(import::overlap_warnings(r.report).size(), 7u);  // all six listed under the cap of 10
    EXPECT_TRUE(import::overlap_warnings(import_parts({part("a", {{V(0, 0, 0), V(1, 1, 1)}})}).report).empty());
}

}  // namespace
