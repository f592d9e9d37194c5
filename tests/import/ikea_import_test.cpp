// Real furniture (../shared/data/ikea, IKEA-Manuals-at-Work, CC-BY-4.0): a few small pieces,
// imported and checked where the answer is known. The full table of all pieces is made by
// scripts/ikea-table (docs/IMPORT.md).

#include <filesystem>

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
    EXPECT_GT(disassembly_counts(m).trees, 0);
}

TEST(Ikea, SmallPiecesAreConnectedAndCanBeTakenApart) {
    if (!have_data()) GTEST_SKIP() << "no " << AOPLAN_IKEA_DIR;
    for (const char* piece : {"Desk/fredrik", "Table/jokkmokk", "Chair/stefan"}) {
        SCOPED_TRACE(piece);
        const auto r = load(piece);
        EXPECT_EQ(r.report.components.size(), 1u);
        EXPECT_GT(r.report.contacts, 0u);
        EXPECT_GT(disassembly_counts(r.model).trees, 0);
    }
}

}  // namespace
