#include "aoplan/import/pose_file.hpp"

#include <filesystem>

#include <Eigen/Geometry>
#include <fmt/format.h>

#include "aoplan/io/model_loader.hpp"
#include "io/json_reader.hpp"

namespace aoplan::import {

PartPose pose_of_state(const std::vector<double>& state) {
    PartPose pose;
    pose.translation = Eigen::Vector3d(state.at(0), state.at(1), state.at(2));
    if (state.size() == 6) {
        // Turns about the fixed axes x, then y, then z: the last one applied is leftmost.
        pose.rotation = (Eigen::AngleAxisd(state[5], Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(state[4], Eigen::Vector3d::UnitY()) *
                         Eigen::AngleAxisd(state[3], Eigen::Vector3d::UnitX()))
                            .toRotationMatrix();
    }
    return pose;
}

namespace {

std::vector<double> state(const io::Reader& in, const io::json& j, const std::string& at) {
    in.require_array(j, at);
    if (j.size() != 3 && j.size() != 6)
        in.fail(at, fmt::format("expected 3 numbers (x, y, z) or 6 (x, y, z and turns rx, ry, rz in radians), not {}", j.size()));
    std::vector<double> out;
    for (std::size_t k = 0; k < j.size(); ++k) out.push_back(in.require_number(j[k], at + "/" + std::to_string(k)));
    return out;
}

}  // namespace

PoseFile parse_pose_file(const std::string& text, const std::string& file) {
    const io::json doc = io::parse_json(text, file);
    const io::Reader in(file);
    if (!doc.is_object()) in.fail("", "expected an object from part ids to their states");
    PoseFile out;
    out.file = file;
    for (auto it = doc.begin(); it != doc.end(); ++it) {
        std::string at = "/";  // not "/" + ...: GCC 12 warns wrongly (-Wrestrict) on that
        at += io::escape_pointer_token(it.key());
        in.require_object(*it, at, {"final_state", "initial_state"});
        if (!it->contains("final_state")) in.fail(at, "no final_state (the part's assembled pose)");
        if (it->contains("initial_state")) (void)state(in, (*it)["initial_state"], at + "/initial_state");
        out.poses[it.key()] = pose_of_state(state(in, (*it)["final_state"], at + "/final_state"));
    }
    return out;
}

PoseFile read_pose_file(const std::string& path) { return parse_pose_file(io::read_file(path), input_name(path)); }

std::vector<PoseFile> directory_pose_files(const std::vector<std::string>& paths) {
    std::vector<PoseFile> out;
    for (const std::string& p : paths) {
        std::error_code ec;
        if (!std::filesystem::is_directory(p, ec)) continue;
        const std::filesystem::path config = std::filesystem::path(p) / "config.json";
        if (std::filesystem::is_regular_file(config, ec)) out.push_back(read_pose_file(config.string()));
    }
    return out;
}

void apply_pose(const PartPose& pose, TriangleMesh& mesh) {
    for (Eigen::Vector3d& v : mesh.vertices) v = pose(v);
}

}  // namespace aoplan::import
