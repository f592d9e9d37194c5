// Part poses from an ASAP-style config.json: the Euler convention worked out by hand, the
// checks of the file, and an import whose meshes are each in their own frame until posed.

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "aoplan/errors.hpp"
#include "aoplan/import/mesh_import.hpp"
#include "aoplan/import/pose_file.hpp"
#include "import/geometry.hpp"

namespace {

using namespace aoplan;
using namespace aoplan::testing;
using Strings = std::vector<std::string>;
using V = Eigen::Vector3d;

constexpr double quarter = std::numbers::pi / 2;

TEST(PoseFile, TurnsAboutTheFixedXThenYThenZ) {
    // rx = ry = rz = 0: a translation.
    EXPECT_TRUE(import::pose_of_state({1, 2, 3})(V(1, 1, 1)).isApprox(V(2, 3, 4)));
    // A quarter turn about x, then one about the fixed z: R = Rz Rx. By hand: x -> x -> y;
    // y -> z -> z; z -> -y -> x. (Turning about z first, Rx Rz, would take x to z.)
    const import::PartPose p = import::pose_of_state({0, 0, 0, quarter, 0, quarter});
    EXPECT_LT((p(V(1, 0, 0)) - V(0, 1, 0)).norm(), 1e-15);
    EXPECT_LT((p(V(0, 1, 0)) - V(0, 0, 1)).norm(), 1e-15);
    EXPECT_LT((p(V(0, 0, 1)) - V(1, 0, 0)).norm(), 1e-15);
    // A quarter turn about y alone: z -> x, x -> -z; then the translation.
    const import::PartPose q = import::pose_of_state({10, 0, 0, 0, quarter, 0});
    EXPECT_LT((q(V(0, 0, 1)) - V(11, 0, 0)).norm(), 1e-15);
    EXPECT_LT((q(V(1, 0, 0)) - V(10, 0, -1)).norm(), 1e-15);
}

TEST(PoseFile, ReadsAsapConfigs) {
    // Shaped like ASAP's assets/beam_assembly/original/config.json (numbers of our own).
    const import::PoseFile f = import::parse_pose_file(R"({
        "2": {"initial_state": [4.5, 9, 0.5, 0, 0, 0], "final_state": [10.25, 3.5, 7, 0, 0, 1.570796]},
        "7": {"final_state": [16, 3.5, 0.75]}})",
                                                       "config.json");
    EXPECT_EQ(f.file, "config.json");
    ASSERT_EQ(f.poses.size(), 2u);
    EXPECT_TRUE(f.poses.at("7").rotation.isIdentity());
    EXPECT_TRUE(f.poses.at("7").translation.isApprox(V(16, 3.5, 0.75)));
    // About a quarter turn about z: (1, 0, 0) -> (0, 1, 0), then the translation.
    EXPECT_TRUE(f.poses.at("2")(V(1, 0, 0)).isApprox(V(10.25, 4.5, 7), 1e-6));
}

std::string error_of(const std::string& text) {
    try {
        (void)import::parse_pose_file(text, "config.json");
    } catch (const InputError& e) {
        return e.what();
    }
    return "no error";
}

TEST(PoseFile, BadFilesNameThePlace) {
    EXPECT_EQ(error_of("[1, 2]"), "config.json: /: expected an object from part ids to their states");
    EXPECT_EQ(error_of(R"({"a": [1, 2, 3]})"), "config.json: /a: expected an object");
    EXPECT_EQ(error_of(R"({"a": {"initial_state": [1, 2, 3]}})"), "config.json: /a: no final_state (the part's assembled pose)");
    EXPECT_EQ(error_of(R"({"a": {"final_state": [1, 2, 3, 4]}})"),
              "config.json: /a/final_state: expected 3 numbers (x, y, z) or 6 (x, y, z and turns rx, ry, rz in radians), not 4");
    EXPECT_EQ(error_of(R"({"a": {"final_state": [1, "2", 3]}})"), "config.json: /a/final_state/1: expected a number");
    EXPECT_EQ(error_of(R"({"a": {"final_state": [1, 2, 3], "initial_state": [1]}})"),
              "config.json: /a/initial_state: expected 3 numbers (x, y, z) or 6 (x, y, z and turns rx, ry, rz in radians), not 1");
    EXPECT_NE(error_of(R"({"a": {"final_state": [1, 2, 3], "state": []}})").find("/a/state: unknown key \"state\""), std::string::npos);
    EXPECT_NE(error_of("{\"a\": {").find("config.json: line 1"), std::string::npos);
}

TEST(PoseFile, ImportPlacesTheMeshesFirst) {
    // Both boxes about their own origins: a is 1 x 2 x 1 in place; b, 2 x 1 x 1, overlaps it.
    // Turned a quarter about z ((x, y, z) -> (-y, x, z): [-1, 0] x [0, 2] x [0, 1]) and moved by
    // (1, 0, 1), b lies on a's top face: [0, 1] x [0, 2] x [1, 2].
    auto parts = [] { return std::vector{part("a", {{V(0, 0, 0), V(1, 2, 1)}}), part("b", {{V(0, 0, 0), V(2, 1, 1)}})}; };
    import::MeshImportOptions o;
    o.tolerance = 0.05;
    const auto loose = import::import_meshes(parts(), o);
    EXPECT_EQ(loose.report.overlaps.size(), 1u);
    o.poses.push_back(import::parse_pose_file(R"({"b": {"final_state": [1, 0, 1, 0, 0, 1.5707963267948966]}})", "config.json"));
    const auto r = import::import_meshes(parts(), o);
    EXPECT_EQ(r.report.posed_parts, 1u);
    EXPECT_TRUE(r.report.overlaps.empty());
    EXPECT_TRUE(in_contact(r.model, "a", "b"));
    EXPECT_EQ(free_of(r.model, "b", "a"), (Strings{"+x", "-x", "+y", "-y", "+z"}));
    // A pose for a part that no mesh gives, or two for one part, is an error of the file.
    o.poses.push_back(import::parse_pose_file(R"({"c": {"final_state": [0, 0, 0]}})", "other.json"));
    try {
        (void)import::import_meshes(parts(), o);
        ADD_FAILURE() << "no error for part c";
    } catch (const InputError& e) {
        EXPECT_EQ(std::string(e.what()), "other.json: /c: no mesh gives the part \"c\" (the parts are a b)");
    }
    o.poses.back() = import::parse_pose_file(R"({"b": {"final_state": [0, 0, 0]}})", "other.json");
    EXPECT_THROW((void)import::import_meshes(parts(), o), InputError);
}

}  // namespace
