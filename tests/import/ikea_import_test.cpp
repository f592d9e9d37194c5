// Real furniture (../shared/data/ikea, IKEA-Manuals-at-Work, CC-BY-4.0): a few small pieces,
// imported and checked where the answer is known, and warned about where they overlap. The full table of all pieces is made by
// scripts/ikea-table (docs/IMPORT.md).

#include <filesystem>
#include <set>
#include <utility>

#include <gtest/gtest.h>

#include "aoplan/import/mesh_import.hpp"
#include "aoplan/import/mesh_reader.hpp"
#include "import/geometry.hpp"

namespace {

using namespace aoplan;
using namespace aoplan::testing;

import::MeshImport load(const std::string& piece) {
    const std::string dir = std::string(AOPLAN_IKEA_DIR) + "/" + piece;
    return import::import_mesh_files(import::mesh_files({dir}), import::MeshImportOptions{});
}

bool have_data() { return std::filesystem::is_directory(AOPLAN_IKEA_DIR); }

TEST(Ikea, LackTableTopLiftsOffItsLegs) {
    if (!have_data()) GTEST_SKIP() << "no " << AOPLAN_IKEA_DIR;
    const auto r = load("Table/lack");
    const Model& m = r.model;
    ASSERT_EQ(m.part_count(), 6u);
    EXPECT_EQ(r.report.components.size(), 1u);  // the contact graph is connected
    // 00 is the top, 01 the shelf, 02..05 the legs; y is up.
    for (const char* leg : {"02", "03", "04", "05"}) {
        EXPECT_TRUE(in_contact(m, "00", leg)) << leg;
        EXPECT_FALSE(blocked(m, "00", leg, "+y")) << leg;
        EXPECT_TRUE(blocked(m, "00", leg, "-y")) << leg;
        EXPECT_TRUE(in_contact(m, "01", leg)) << leg;
    }
    // The top cannot drop through the shelf below it.
    EXPECT_TRUE(blocked(m, "00", "01", "-y"));
    // The meshes are in assembled pose: nothing overlaps.
    EXPECT_TRUE(r.report.overlaps.empty()) << import::overlap_warnings(r.report).front();
    EXPECT_GT(disassembly_counts(m).trees, 0);
}

TEST(Ikea, SmallPiecesAreConnectedAndCanBeTakenApart) {
    if (!have_data()) GTEST_SKIP() << "no " << AOPLAN_IKEA_DIR;
    for (const char* piece : {"Desk/fredrik", "Table/jokkmokk", "Chair/stefan"}) {
        SCOPED_TRACE(piece);
        const auto r = load(piece);
        EXPECT_EQ(r.report.components.size(), 1u);
        EXPECT_GT(r.report.contacts, 0u);
        EXPECT_TRUE(r.report.overlaps.empty()) << import::overlap_warnings(r.report).front();
        EXPECT_GT(disassembly_counts(r.model).trees, 0);
    }
}

TEST(Ikea, OverlapsAreFoundWhereTheMeshesInterpenetrate) {
    if (!have_data()) GTEST_SKIP() << "no " << AOPLAN_IKEA_DIR;
    // Bench/silveran: a corner of part 03's surface is 7.6 mm inside part 02, a closed mesh,
    // at the default tolerance of 4 mm (an independent check: the distance from that point to
    // each of 02's triangles).
    const auto r = load("Bench/silveran");
    ASSERT_EQ(r.report.overlaps.size(), 1u);
    const import::PartOverlap& o = r.report.overlaps[0];
    EXPECT_EQ(o.first, "02");
    EXPECT_EQ(o.second, "03");
    EXPECT_NEAR(o.depth, 0.00762, 1e-5);
    // Lowered by 5 cm (more than half its thickness of 8.9 cm), LACK's top sinks into its four
    // legs, and each of those pairs is found.
    auto parts = std::vector<import::PartMesh>{};
    for (const std::string& f : import::mesh_files({std::string(AOPLAN_IKEA_DIR) + "/Table/lack"}))
        parts.push_back({std::filesystem::path(f).stem().string(), f, import::read_mesh(f)});
    for (Eigen::Vector3d& v : parts[0].mesh.vertices) v.y() -= 0.05;
    const auto sunk = import::import_meshes(std::move(parts), import::MeshImportOptions{});
    std::set<std::pair<std::string, std::string>> pairs;
    for (const auto& p : sunk.report.overlaps) pairs.insert({p.first, p.second});
    for (const char* leg : {"02", "03", "04", "05"}) EXPECT_EQ(pairs.count({"00", leg}), 1u) << leg;
}

}  // namespace
