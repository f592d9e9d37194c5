// The import-matrices and import-meshes commands: files in, a model out that the planner
// accepts; exit status 2 with a precise message for bad input.

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include "aoplan/import/triangle_mesh.hpp"
#include "aoplan/io/model_loader.hpp"
#include "support/cli_fixture.hpp"
#include "support/products.hpp"

namespace {

namespace fs = std::filesystem;

using aoplan::testing::Outcome;
using aoplan::testing::slurp;

class ImportCli : public aoplan::testing::CliFixture {};

TEST_F(ImportCli, MatricesToAModelThePlannerUses) {
    const std::string l = write("l.csv", ",A,B,C\nA,0,1,0\nB,1,0,1\nC,0,1,0\n");
    const std::string z = write("z.csv", ",A,B,C\nA,0,0,0\nB,1,0,0\nC,1,1,0\n");
    const Outcome r = run("import-matrices --liaisons " + l + " --z " + z + " --convention blocked -o " + path("m.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("3 parts, 2 contacts, 1 blocking entries; directions +z -z"), std::string::npos) << r.out;
    EXPECT_EQ(run("check " + path("m.json")).status, 0);
    // C is at the bottom and A on top: A lifts off first, or C drops off first.
    const Outcome c = run("count " + path("m.json") + " --mode disassembly --json");
    EXPECT_EQ(c.status, 0) << c.err;
    EXPECT_NE(c.out.find("\"trees\":2"), std::string::npos) << c.out;
}

TEST_F(ImportCli, MatrixErrorsExitTwo) {
    const std::string l = write("l.csv", "0,1\n0,0\n");
    const Outcome r = run("import-matrices --liaisons " + l + " --convention free -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("the liaison matrix is not symmetric"), std::string::npos) << r.err;
    EXPECT_EQ(run("import-matrices --liaisons " + l + " --convention maybe -o " + path("m.json")).status, 2);
    EXPECT_EQ(run("import-matrices --liaisons " + path("none.csv") + " --convention free -o " + path("m.json")).status, 2);
}

// Inputs that crashed earlier builds (../shared/fuzz-inputs, README there) that this build
// handles: each is refused with status 2 and a message naming the file and the place.
TEST_F(ImportCli, EarlierCrashInputsExitTwoNamingThePlace) {
    const fs::path dir = fs::path(AOPLAN_IKEA_DIR).parent_path().parent_path() / "fuzz-inputs";
    if (!fs::exists(dir)) GTEST_SKIP() << "no " << dir;
    const std::string overflow = (dir / "number_overflow.json").string();
    Outcome r = run("check " + overflow);
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "error: " + overflow + ": line 1, column 1: the number 1e400 is too large\n");
    for (const char* csv : {"min-non-utf8-label.csv", "non_utf8_header.csv"}) {
        const std::string file = (dir / csv).string();
        r = run("import-matrices --liaisons " + file + " --convention blocked -o " + path("m.json"));
        EXPECT_EQ(r.status, 2) << csv;
        EXPECT_NE(r.err.find("error: " + file + ": line 1, column "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find("not UTF-8 text"), std::string::npos) << r.err;
        EXPECT_FALSE(fs::exists(path("m.json")));
    }
    // A names file and a mesh file name that are not UTF-8.
    const std::string names = write("names.txt", "a\nb\xFF\n");
    r = run("import-matrices --liaisons " + (dir / "liaisons_2x2.csv").string() + " --names " + names +
            " --convention blocked -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "error: " + names + ": line 2, column 2: not UTF-8 text (part names must be UTF-8)\n");
    const std::string cube = slurp(dir / "cube.obj");
    const std::string odd = write("caf\xE9.obj", cube);
    r = run("import-meshes " + odd + " " + (dir / "cube.obj").string() + " -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("the file name is not UTF-8, and it names the part: rename the file"), std::string::npos) << r.err;
    // PLY files that crash, abort or bloat the mesh library: read in a child process, checked by
    // its validation step, and the header held to an end and its counts against the file's size.
    const struct {
        const char* file;
        const char* words;
    } meshes[] = {
        {"ply_face_index_negative.ply", "Validation failed"},
        {"ply_face_index_out_of_range.ply", "Validation failed"},
        {"ply_postprocess_segv.ply", "Validation failed"},
        {"ply_reader_segv.ply", "header: no end_header line in the first 1000 lines: not a PLY file"},
        {"ply_triangulate_abort.ply", "the mesh library crashed reading this file"},
        {"ply_vertex_count_bomb.ply", "the PLY header declares 1000000001 elements, more than the file's 202 bytes hold"},
    };
    for (const auto& m : meshes) {
        const std::string file = (dir / m.file).string();
        r = run("import-meshes " + file + " " + (dir / "cube.obj").string() + " -o " + path("m.json"));
        EXPECT_EQ(r.status, 2) << m.file;
        EXPECT_NE(r.err.find("error: " + file + ": "), std::string::npos) << r.err;
        EXPECT_NE(r.err.find(m.words), std::string::npos) << m.file << ": " << r.err;
        EXPECT_FALSE(fs::exists(path("m.json")));
    }
}

// Found by fuzzing (docs/FUZZING.md): assimp's PLY reader loops without end on a header with no
// end_header line (or one glued to more text), so that 28 bytes held the command for the
// child's 120 s alarm. The header is
// refused before the child starts; the message says so (through the child it would say
// "crashed reading this file (signal 14)").
TEST_F(ImportCli, PlyHeaderWithoutEndExitsTwo) {
    const std::string cube = write("cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    for (const std::string& header : {std::string("ply\nformat ascii 1.0\nelement vertex 1\n"),
                                      std::string("ply\nformat binary_lit\xFF\xFF\xFF\x03\x00\x17\x00", 28),
                                      std::string("ply\nformat ascii 1.0\nelement vertex 3\nend_headerend_header\n0 0 0\n")}) {
        const std::string ply = write("open.ply", header);
        const Outcome r = run("import-meshes " + ply + " " + cube + " -o " + path("m.json"));
        EXPECT_EQ(r.status, 2);
        EXPECT_EQ(r.err, "error: " + ply + ": header: no end_header line in the first 1000 lines: not a PLY file\n");
        EXPECT_FALSE(fs::exists(path("m.json")));
    }
}

// The header's counts are added without wrapping around: two near 2^64 are not a small total
// that lets assimp allocate for them.
TEST_F(ImportCli, PlyCountsThatWrapAroundExitTwo) {
    const std::string cube = write("cube.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const std::string ply = write("wrap.ply", "ply\nformat ascii 1.0\nelement vertex 18446744073709551615\nproperty float x\n"
                                              "element face 2\nproperty list uchar int vertex_indices\nend_header\n0\n");
    const Outcome r = run("import-meshes " + ply + " " + cube + " -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("error: " + ply + ": the PLY header declares 18446744073709551615 elements, more than the file's"),
              std::string::npos)
        << r.err;
}

TEST_F(ImportCli, MeshesFromADirectory) {
    fs::create_directories(path("parts"));
    {
        std::ofstream a(path("parts/base.obj")), b(path("parts/top.obj"));
        aoplan::import::write_obj(a, aoplan::import::box_mesh({0, 0, 0}, {1, 1, 1}));
        aoplan::import::write_obj(b, aoplan::import::box_mesh({0, 0, 1}, {1, 1, 1.5}));
    }
    write("parts/readme.txt", "not a mesh\n");
    const Outcome r = run("import-meshes " + path("parts") + " --directions 26 --tolerance 0.02 -o " + path("m.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("2 parts, 24 triangles"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("tolerance 0.02\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 contacts, 0 blocking entries, 26 directions"), std::string::npos) << r.out;
    const aoplan::Model m = aoplan::load_model(path("m.json"));
    ASSERT_EQ(m.part_count(), 2u);
    EXPECT_EQ(m.parts[1].id, "top");
    EXPECT_EQ(m.parts[1].mesh, "parts/top.obj");
    EXPECT_EQ(m.name, "parts");
    EXPECT_EQ(run("check " + path("m.json")).status, 0);
    // The same import again writes the same file.
    const std::string first = slurp(path("m.json"));
    ASSERT_EQ(run("import-meshes " + path("parts/base.obj") + " " + path("parts/top.obj") + " --directions 26 --tolerance 0.02 -o " + path("m.json")).status, 0);
    EXPECT_EQ(slurp(path("m.json")), first);
}

TEST_F(ImportCli, UnreadableOrEmptyMeshExitsTwo) {
    const std::string bad = write("bad.stl", "solid nothing\nthis is not STL\n");
    const std::string empty = write("empty.obj", "# no faces\nv 0 0 0\n");
    const std::string good = write("good.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    Outcome r = run("import-meshes " + bad + " " + good + " -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find(bad), std::string::npos) << r.err;
    r = run("import-meshes " + empty + " " + good + " -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("empty.obj"), std::string::npos) << r.err;
    r = run("import-meshes " + path("missing") + " -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("no such file or directory"), std::string::npos) << r.err;
    EXPECT_EQ(run("import-meshes " + good + " --directions 7 -o " + path("m.json")).status, 2);
    EXPECT_EQ(run("import-meshes " + good + " --tolerance -1 -o " + path("m.json")).status, 2);
}

TEST_F(ImportCli, MeshesWithGravityAndFixture) {
    fs::create_directories(path("parts"));
    {
        std::ofstream a(path("parts/base.obj")), b(path("parts/top.obj"));
        aoplan::import::write_obj(a, aoplan::import::box_mesh({0, 0, 0}, {2, 2, 1}));
        aoplan::import::write_obj(b, aoplan::import::box_mesh({0, 0, 1}, {1, 1, 1.5}));
    }
    Outcome r = run("import-meshes " + path("parts") + " --gravity -z --fixture top -o " + path("m.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\n  gravity -z; fixture top\n"), std::string::npos) << r.out;
    aoplan::Model m = aoplan::load_model(path("m.json"));
    ASSERT_TRUE(m.gravity && m.fixture);
    EXPECT_EQ(m.directions[*m.gravity].name, "-z");
    EXPECT_EQ(m.parts[*m.fixture].id, "top");
    // largest: base's box is 2 x 2 x 1, top's 1 x 1 x 0.5.
    r = run("import-meshes " + path("parts") + " --fixture largest -o " + path("m.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\n  fixture base (the largest bounding box: volume 4)\n"), std::string::npos) << r.out;
    m = aoplan::load_model(path("m.json"));
    EXPECT_FALSE(m.gravity.has_value());
    ASSERT_TRUE(m.fixture.has_value());
    EXPECT_EQ(m.parts[*m.fixture].id, "base");
    // Unknown names: usage errors, exit 2, and no model written.
    fs::remove(path("m.json"));
    r = run("import-meshes " + path("parts") + " --gravity down -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--gravity: unknown direction \"down\" (the directions are +x -x +y -y +z -z)"), std::string::npos) << r.err;
    r = run("import-meshes " + path("parts") + " --directions 26 --gravity -x-y -o " + path("m.json"));
    EXPECT_EQ(r.status, 0) << r.err;
    fs::remove(path("m.json"));
    r = run("import-meshes " + path("parts") + " --fixture base.obj -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--fixture: unknown part \"base.obj\" (the parts are base top, or \"largest\""), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("m.json")));
    // Near misses get the nearest name.
    r = run("import-meshes " + path("parts") + " --gravity -Z -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--gravity: unknown direction \"-Z\" (did you mean \"-z\"?)"), std::string::npos) << r.err;
    r = run("import-meshes " + path("parts") + " --fixture Base -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--fixture: unknown part \"Base\" (did you mean \"base\"?)"), std::string::npos) << r.err;
}

TEST_F(ImportCli, OverlappingMeshesWarnOnStandardError) {
    // Two meshes each about its own origin: the cube and the slab overlap by 0.5 + 0.1 at the
    // origin (the middle of both), far more than the tolerance.
    fs::create_directories(path("parts"));
    {
        std::ofstream a(path("parts/cube.obj")), b(path("parts/slab.obj"));
        aoplan::import::write_obj(a, aoplan::import::box_mesh({-0.5, -0.5, -0.5}, {0.5, 0.5, 0.5}));
        aoplan::import::write_obj(b, aoplan::import::box_mesh({-2, -2, -0.1}, {2, 2, 0.1}));
    }
    const Outcome r = run("import-meshes " + path("parts") + " --tolerance 0.01 -o " + path("m.json"));
    ASSERT_EQ(r.status, 0) << r.err;  // a warning: the model is written all the same
    EXPECT_EQ(r.err,
              "warning: 1 pair of parts overlaps by more than the tolerance 0.01 (meshes not in assembled pose, or at different "
              "scales?); the blocking computed there is not to be trusted:\n"
              "  cube and slab overlap by at least 0.6, at (0, 0, 0)\n");
    EXPECT_EQ(r.out.find("warning"), std::string::npos) << r.out;
    EXPECT_EQ(aoplan::load_model(path("m.json")).part_count(), 2u);
    // With the model on standard output the summary is on standard error too, and the warning after it.
    const Outcome piped = run("import-meshes " + path("parts") + " --tolerance 0.01 -o -");
    ASSERT_EQ(piped.status, 0) << piped.err;
    EXPECT_NE(piped.err.find(" pair sweeps)\nwarning: 1 pair of parts overlaps"), std::string::npos) << piped.err;
}

TEST_F(ImportCli, PoseFileOfTheFolderPlacesTheMeshes) {
    // b.obj in its own frame overlaps a.obj; the folder's config.json (ASAP's format) turns it a
    // quarter about z and lifts it onto a's top face (see pose_file_test).
    fs::create_directories(path("parts"));
    {
        std::ofstream a(path("parts/a.obj")), b(path("parts/b.obj"));
        aoplan::import::write_obj(a, aoplan::import::box_mesh({0, 0, 0}, {1, 2, 1}));
        aoplan::import::write_obj(b, aoplan::import::box_mesh({0, 0, 0}, {2, 1, 1}));
    }
    write("parts/config.json", R"({"b": {"initial_state": [5, 5, 0], "final_state": [1, 0, 1, 0, 0, 1.5707963267948966]}})");
    Outcome r = run("import-meshes " + path("parts") + " --tolerance 0.02 -o " + path("m.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("\n  poses of 1 part from " + path("parts") + "/config.json\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("1 contacts, 0 blocking entries"), std::string::npos) << r.out;
    EXPECT_EQ(r.err, "");
    // The meshes named on the command line are not posed: the folder's file is not looked at.
    r = run("import-meshes " + path("parts/a.obj") + " " + path("parts/b.obj") + " --tolerance 0.02 -o " + path("m.json"));
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.err.find("warning: 1 pair of parts overlaps"), std::string::npos) << r.err;
    write("parts/config.json", R"({"c": {"final_state": [0, 0, 0]}})");
    r = run("import-meshes " + path("parts") + " -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("config.json: /c: no mesh gives the part \"c\" (the parts are a b)"), std::string::npos) << r.err;
}

// `aoplan` itself does not load the importers' libraries (docs/DECISIONS.md, "Start-up"): the
// dynamic loader's list of what it would load names neither FCL nor assimp, and the import
// commands run in `aoplan-import`, beside it.
TEST_F(ImportCli, TheToolLoadsNoImporterLibraries) {
    const Outcome loaded = run_program("LD_TRACE_LOADED_OBJECTS=1 " + std::string(AOPLAN_CLI), "");
    ASSERT_EQ(loaded.status, 0) << loaded.err;
    EXPECT_NE(loaded.out.find("libc.so"), std::string::npos) << loaded.out;  // the list is there
    EXPECT_EQ(loaded.out.find("libassimp"), std::string::npos) << loaded.out;
    EXPECT_EQ(loaded.out.find("libfcl"), std::string::npos) << loaded.out;
    EXPECT_TRUE(fs::exists(fs::path(AOPLAN_CLI).parent_path() / "aoplan-import"));
}

// Without aoplan-import beside it, `aoplan` still knows the import commands' options, and says
// what is missing when one is run.
TEST_F(ImportCli, WithoutTheHelperTheImportCommandsSaySo) {
    fs::create_directories(path("alone"));
    const std::string alone = path("alone/aoplan");
    fs::copy_file(AOPLAN_CLI, alone);
    const Outcome help = run_program(alone, "import-matrices --help");
    EXPECT_EQ(help.status, 0) << help.err;
    EXPECT_NE(help.out.find("--liaisons"), std::string::npos) << help.out;
    EXPECT_EQ(run_program(alone, "import-matrices --convention blocked -o " + path("m.json")).status, 2);  // no --liaisons
    const std::string l = write("l.csv", "0,1\n1,0\n");
    const Outcome r = run_program(alone, "import-matrices --liaisons " + l + " --convention blocked -o " + path("m.json"));
    EXPECT_EQ(r.status, 2);
    EXPECT_EQ(r.err, "error: cannot run " + path("alone/aoplan-import") +
                         " (No such file or directory), which carries out the import commands: it belongs beside aoplan\n");
    EXPECT_FALSE(fs::exists(path("m.json")));
    // The same command through the build's aoplan, with its helper beside it, works.
    EXPECT_EQ(run("import-matrices --liaisons " + l + " --convention blocked -o " + path("m.json")).status, 0);
}

}  // namespace
