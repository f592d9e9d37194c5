// Mesh import on hand-built geometry with known answers: a stack, a peg in a blind hole, a
// drawer in a cabinet, a lid with a lip, a three-piece interlock, open and sloppy meshes.

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/import/mesh_import.hpp"
#include "aoplan/import/sweep_raster.hpp"
#include "import/geometry.hpp"

namespace {

using namespace aoplan;
using namespace aoplan::testing;
using Strings = std::vector<std::string>;
using V = Eigen::Vector3d;

TEST(MeshImport, StackOfBoxes) {
    const auto r = import_parts({part("a", {{V(0, 0, 0), V(1, 1, 1)}}), part("b", {{V(0, 0, 1), V(1, 1, 2)}}),
                        part("c", {{V(0, 0, 2), V(1, 1, 3)}})});
    const Model& m = r.model;
    EXPECT_TRUE(in_contact(m, "a", "b"));
    EXPECT_TRUE(in_contact(m, "b", "c"));
    EXPECT_FALSE(in_contact(m, "a", "c"));
    EXPECT_EQ(free_of(m, "b", "a"), (Strings{"+x", "-x", "+y", "-y", "+z"}));
    EXPECT_EQ(free_of(m, "c", "b"), (Strings{"+x", "-x", "+y", "-y", "+z"}));
    // a and c do not touch, but a moving up runs into c.
    EXPECT_EQ(free_of(m, "a", "c"), (Strings{"+x", "-x", "+y", "-y", "-z"}));
    EXPECT_EQ(r.report.contacts, 2u);
    EXPECT_EQ(r.report.blocking_entries, 1u);
    EXPECT_EQ(r.report.components.size(), 1u);
    EXPECT_GT(disassembly_counts(m).trees, 0);
}

TEST(MeshImport, PegInBlindHoleLeavesOnlyUpwards) {
    for (double fit : {0.0, 0.01, -0.01}) {  // exact, a gap, a slight interpenetration
        SCOPED_TRACE(fit);
        const auto r = import_parts({part("block", holed_block()), part("peg", {{V(1 + fit, 1 + fit, 1 + std::max(fit, 0.0)), V(2 - fit, 2 - fit, 4)}})});
        EXPECT_TRUE(in_contact(r.model, "peg", "block"));
        EXPECT_EQ(free_of(r.model, "peg", "block"), (Strings{"+z"}));
        EXPECT_EQ(free_of(r.model, "block", "peg"), (Strings{"-z"}));
    }
}

TEST(MeshImport, OpenMeshStillBlocks) {
    // The block without the bottom face of its base, and the peg without its top face.
    import::PartMesh block = part("block", holed_block());
    block.mesh.triangles.erase(block.mesh.triangles.begin(), block.mesh.triangles.begin() + 2);
    import::PartMesh peg = part("peg", {{V(1, 1, 1), V(2, 2, 4)}});
    peg.mesh.triangles.erase(peg.mesh.triangles.begin() + 2, peg.mesh.triangles.begin() + 4);
    const auto r = import_parts({block, peg});
    EXPECT_EQ(free_of(r.model, "peg", "block"), (Strings{"+z"}));
}

TEST(MeshImport, DrawerSlidesOutOfItsCabinet) {
    const std::vector<Box> cabinet = {{V(0, 0, 0), V(4, 3, 0.2)}, {V(0, 0, 1.8), V(4, 3, 2)}, {V(0, 0, 0.2), V(0.2, 3, 1.8)},
                                      {V(0.2, 0, 0.2), V(4, 0.2, 1.8)}, {V(0.2, 2.8, 0.2), V(4, 3, 1.8)}};
    const auto r = import_parts({part("cabinet", cabinet), part("drawer", {{V(0.2, 0.2, 0.2), V(4, 2.8, 1.8)}})}, 0.02);
    EXPECT_EQ(free_of(r.model, "drawer", "cabinet"), (Strings{"+x"}));
    EXPECT_EQ(disassembly_counts(r.model).trees, 1);
}

TEST(MeshImport, LidWithALipLiftsOff) {
    const std::vector<Box> box = {{V(0, 0, 0), V(3, 3, 0.2)}, {V(0, 0, 0.2), V(0.2, 3, 2)}, {V(2.8, 0, 0.2), V(3, 3, 2)},
                                  {V(0.2, 0, 0.2), V(2.8, 0.2, 2)}, {V(0.2, 2.8, 0.2), V(2.8, 3, 2)}};
    const std::vector<Box> lid = {{V(-0.2, -0.2, 2), V(3.2, 3.2, 2.2)}, {V(-0.2, -0.2, 1.6), V(0, 3.2, 2)}, {V(3, -0.2, 1.6), V(3.2, 3.2, 2)},
                                  {V(0, -0.2, 1.6), V(3, 0, 2)}, {V(0, 3, 1.6), V(3, 3.2, 2)}};
    const auto with_lip = import_parts({part("box", box), part("lid", lid)}, 0.02);
    EXPECT_EQ(free_of(with_lip.model, "lid", "box"), (Strings{"+z"}));
    // A flat lid also slides off sideways.
    const auto flat = import_parts({part("box", box), part("lid", {lid[0]})}, 0.02);
    EXPECT_EQ(free_of(flat.model, "lid", "box"), (Strings{"+x", "-x", "+y", "-y", "+z"}));
}

// Three connected pieces of a 3x3x3 cube of unit voxels that no single translation separates.
std::vector<Box> voxels(const std::vector<std::array<int, 3>>& cells) {
    std::vector<Box> out;
    for (const auto& c : cells) out.push_back({V(c[0], c[1], c[2]), V(c[0] + 1, c[1] + 1, c[2] + 1)});
    return out;
}

TEST(MeshImport, ThreePieceInterlockHasNoDisassembly) {
    const auto a = voxels({{1, 0, 1}, {1, 1, 1}, {1, 1, 2}, {1, 2, 2}, {2, 1, 2}});
    const auto b = voxels({{0, 0, 0}, {0, 0, 1}, {0, 0, 2}, {0, 1, 2}, {0, 2, 0}, {1, 0, 0}, {1, 1, 0}, {1, 2, 0}, {2, 0, 0}, {2, 1, 0}});
    const auto c = voxels({{0, 1, 0}, {0, 1, 1}, {0, 2, 1}, {0, 2, 2}, {1, 0, 2}, {1, 2, 1}, {2, 0, 1}, {2, 0, 2}, {2, 1, 1}, {2, 2, 0}, {2, 2, 1}, {2, 2, 2}});
    const auto r = import_parts({part("a", a), part("b", b), part("c", c)});
    const Model& m = r.model;
    const std::vector<std::vector<Box>> pieces = {a, b, c};
    for (std::size_t i = 0; i < 3; ++i)
        for (std::size_t j = 0; j < 3; ++j)
            for (const Direction& d : m.directions) {
                if (i == j) continue;
                EXPECT_EQ(blocked(m, m.parts[i].id, m.parts[j].id, d.name), parts_blocked(pieces[i], pieces[j], integer_vector(d)))
                    << m.parts[i].id << " along " << d.name << " against " << m.parts[j].id;
            }
    const TreeCounts counts = disassembly_counts(m);
    EXPECT_EQ(counts.trees, 0);
}

TEST(MeshImport, DiagonalDirections) {
    // b sits on a's +x+y edge: touching along a line; along +x+y a runs into b.
    const auto r = import_parts({part("a", {{V(0, 0, 0), V(1, 1, 1)}}), part("b", {{V(1, 1, 0), V(2, 2, 1)}})}, 0.05, 26);
    EXPECT_EQ(r.model.directions.size(), 26u);
    EXPECT_TRUE(in_contact(r.model, "a", "b"));
    EXPECT_TRUE(blocked(r.model, "a", "b", "+x+y"));
    EXPECT_TRUE(blocked(r.model, "a", "b", "+x+y+z"));
    EXPECT_FALSE(blocked(r.model, "a", "b", "+x"));
    EXPECT_FALSE(blocked(r.model, "a", "b", "+x-y"));
}

TEST(MeshImport, ToleranceDecidesContact) {
    auto pair = [](double gap) { return std::vector{part("a", {{V(0, 0, 0), V(1, 1, 1)}}), part("b", {{V(0, 0, 1 + gap), V(1, 1, 2)}})}; };
    EXPECT_EQ(import_parts(pair(0.03)).report.contacts, 1u);
    EXPECT_EQ(import_parts(pair(0.08)).report.contacts, 0u);
    EXPECT_TRUE(blocked(import_parts(pair(0.08)).model, "a", "b", "+z"));
    // The default is chosen from the size and reported.
    import::MeshImportOptions o;
    const auto r = import::import_meshes(pair(0.001), o);
    EXPECT_TRUE(r.report.tolerance_chosen);
    EXPECT_DOUBLE_EQ(r.report.tolerance, import::default_tolerance(r.report.size));
    EXPECT_EQ(r.report.contacts, 1u);
}

TEST(MeshImport, TinyTolerancesAreBoundedOrRefused) {
    // Three cubes side by side: seen along y, a and b project onto squares that share only an
    // edge, a window of width zero. A tiny tolerance there once asked for a grid of 10^152 rays
    // (the margin grows with the spacing); now the grid is coarsened until it fits max_rays.
    auto cubes = [] {
        return std::vector{part("a", {{V(0, 0, 0), V(1, 1, 1)}}), part("b", {{V(1, 0, 0), V(2, 1, 1)}}),
                           part("c", {{V(2, 0, 0), V(3, 1, 1)}})};
    };
    import::MeshImportOptions o;
    o.max_rays = std::size_t{1} << 12;
    const auto coarse = import::import_meshes(cubes(), o);
    o.tolerance = 1e-8;
    const auto fine = import::import_meshes(cubes(), o);
    EXPECT_EQ(fine.report.contacts, 2u);
    for (const std::string d : {"+x", "-x", "+y", "-y", "+z", "-z"}) {
        EXPECT_EQ(blocked(fine.model, "a", "c", d), d == "+x") << d;
        EXPECT_EQ(blocked(fine.model, "a", "b", d), blocked(coarse.model, "a", "b", d)) << d;
    }
    // The grid itself, seen along y, stays within its rays.
    const std::vector<import::TriangleMesh> meshes{cubes()[0].mesh, cubes()[1].mesh};
    const import::SweepRaster along_y(meshes, V(0, 1, 0));
    for (double tolerance : {1e-2, 1e-5, 1e-8}) {
        const import::SweepVerdict v = along_y.test(0, 1, {tolerance, std::size_t{1} << 12});
        EXPECT_LE(v.rays, std::size_t{1} << 12) << tolerance;
        EXPECT_GT(v.rays, std::size_t{1} << 8) << tolerance;  // not coarser than it must be
        EXPECT_FALSE(v.forward || v.backward) << tolerance;   // side by side: sliding along y is free
    }
    // Below a billionth of the size (the diagonal, sqrt(11)), a tolerance means nothing.
    o.tolerance = 1e-300;
    try {
        (void)import::import_meshes(cubes(), o);
        ADD_FAILURE() << "a tolerance of 1e-300 was accepted";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()).rfind("command line: --tolerance: the tolerance 1e-300 is below a billionth of the "
                                              "model's size (3.31662",
                                              0),
                  0u)
            << e.what();
    }
}

TEST(MeshImport, DegenerateTrianglesAreDropped) {
    import::PartMesh a = part("a", {{V(0, 0, 0), V(1, 1, 1)}});
    a.mesh.vertices.emplace_back(0.5, 0.5, 0.5);
    const auto k = static_cast<std::uint32_t>(a.mesh.vertices.size() - 1);
    a.mesh.triangles.push_back({k, k, 0});  // repeated corner
    a.mesh.triangles.push_back({0, 1, 1});
    const auto r = import_parts({a, part("b", {{V(0, 0, 1), V(1, 1, 2)}})});
    EXPECT_EQ(r.report.degenerate_triangles, 2u);
    EXPECT_EQ(r.report.triangles, 24u);
}

TEST(MeshImport, BadInput) {
    EXPECT_THROW((void)import_parts({}), InputError);
    EXPECT_THROW((void)import_parts({part("a", {{V(0, 0, 0), V(1, 1, 1)}}), part("a", {{V(0, 0, 1), V(1, 1, 2)}})}), InputError);
    import::PartMesh flat{"flat", "flat.obj", {}};
    flat.mesh.vertices = {V(0, 0, 0), V(1, 0, 0), V(2, 0, 0)};
    flat.mesh.triangles = {{0, 1, 2}};
    EXPECT_THROW((void)import_parts({flat, part("b", {{V(0, 0, 1), V(1, 1, 2)}})}), InputError);
    EXPECT_THROW((void)import_parts({part("b", {{V(0, 0, 1), V(1, 1, 2)}})}, -1.0), InputError);
}

TEST(MeshImport, ReportsComponentsOfTheContactGraph) {
    const auto r = import_parts({part("a", {{V(0, 0, 0), V(1, 1, 1)}}), part("b", {{V(5, 0, 0), V(6, 1, 1)}})});
    EXPECT_EQ(r.report.components, (std::vector<Strings>{{"a"}, {"b"}}));
}

TEST(MeshImport, GravityAndFixtureAreWritten) {
    auto stack = [] { return std::vector{part("base", {{V(0, 0, 0), V(1, 1, 1)}}), part("top", {{V(0, 0, 1), V(1, 1, 2)}})}; };
    import::MeshImportOptions o;
    o.tolerance = 0.05;
    o.gravity = "-z";
    o.fixture = "base";
    const auto r = import::import_meshes(stack(), o);
    ASSERT_TRUE(r.model.gravity && r.model.fixture);
    EXPECT_EQ(r.model.directions[*r.model.gravity].name, "-z");
    EXPECT_EQ(r.model.parts[*r.model.fixture].id, "base");
    EXPECT_FALSE(r.report.fixture_largest);
    // Neither given: neither set.
    const auto plain = import_parts(stack());
    EXPECT_FALSE(plain.model.gravity || plain.model.fixture);
    // Unknown names are input errors that say what there is.
    o.gravity = "+w";
    try {
        (void)import::import_meshes(stack(), o);
        ADD_FAILURE() << "no error for --gravity +w";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "command line: --gravity: unknown direction \"+w\" (did you mean \"+x\", \"+y\" or \"+z\"?) (the directions are +x -x +y -y +z -z)");
    }
    o.gravity = "-z";
    o.fixture = "bottom";
    try {
        (void)import::import_meshes(stack(), o);
        ADD_FAILURE() << "no error for --fixture bottom";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("--fixture: unknown part \"bottom\" (the parts are base top, or \"largest\""), std::string::npos) << e.what();
    }
}

TEST(MeshImport, LargestFixtureHasTheLargestBoundingBox) {
    // Bounding-box volumes: cube 1; slab 3 x 0.5 x 0.5 = 0.75; the two small cubes of "far",
    // (0, 0, 1)-(0.2, 0.2, 1.2) and (3, 3, 1.5)-(3.2, 3.2, 1.7), 3.2 x 3.2 x 0.7 = 7.168,
    // though their own volume is only 0.016.
    const auto parts = [] {
        return std::vector{part("cube", {{V(0, 0, 0), V(1, 1, 1)}}), part("slab", {{V(0, 0, 1), V(3, 0.5, 1.5)}}),
                           part("far", {{V(0, 0, 1), V(0.2, 0.2, 1.2)}, {V(3, 3, 1.5), V(3.2, 3.2, 1.7)}})};
    };
    import::MeshImportOptions o;
    o.tolerance = 0.05;
    o.fixture = "largest";
    const auto r = import::import_meshes(parts(), o);
    ASSERT_TRUE(r.model.fixture.has_value());
    EXPECT_EQ(r.model.parts[*r.model.fixture].id, "far");
    EXPECT_TRUE(r.report.fixture_largest);
    EXPECT_NEAR(r.report.fixture_volume, 7.168, 1e-12);
    // A part called "largest" is meant by its id.
    auto named = parts();
    named[0].id = "largest";
    const auto byid = import::import_meshes(named, o);
    EXPECT_EQ(byid.model.parts[*byid.model.fixture].id, "largest");
    EXPECT_FALSE(byid.report.fixture_largest);
}

}  // namespace
