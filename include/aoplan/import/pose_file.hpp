#pragma once
// Part poses from an assembly folder's config.json, in the format of the ASAP assemblies
// (github.com/yunshengtian/ASAP, assets/*/config.json): a JSON object from part id (the mesh
// file's name without the extension) to {"final_state": STATE, "initial_state": STATE}, where a
// STATE is [x, y, z] or [x, y, z, rx, ry, rz]: a translation, and angles in radians of turns
// about the fixed x, then y, then z axis (SciPy's Euler "xyz"). The final state is the part's
// assembled pose: its mesh's points p become R p + t. The initial state (where the part lies
// before assembly) is read for its form and not used. Parts not listed keep their mesh as it is.

#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aoplan/import/triangle_mesh.hpp"

namespace aoplan::import {

struct PartPose {
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d translation = Eigen::Vector3d::Zero();

    // R p + t.
    [[nodiscard]] Eigen::Vector3d operator()(const Eigen::Vector3d& p) const { return rotation * p + translation; }
};

struct PoseFile {
    std::string file;                       // where it was read from, for messages
    std::map<std::string, PartPose> poses;  // by part id
};

// The pose of a STATE (3 or 6 numbers, as above).
[[nodiscard]] PartPose pose_of_state(const std::vector<double>& state);

// Reads and checks a config.json; throws InputError naming the file and the place.
[[nodiscard]] PoseFile read_pose_file(const std::string& path);
[[nodiscard]] PoseFile parse_pose_file(const std::string& text, const std::string& file);

// The config.json of each directory among `paths` that has one, in the order given.
[[nodiscard]] std::vector<PoseFile> directory_pose_files(const std::vector<std::string>& paths);

// Moves every vertex of the mesh by the pose.
void apply_pose(const PartPose& pose, TriangleMesh& mesh);

}  // namespace aoplan::import
