#pragma once
// Part meshes in assembled pose to a model (DESIGN §10): contacts where surfaces come within
// the tolerance, and for every ordered pair and direction whether translating the one part all
// the way out collides with the other. docs/IMPORT.md describes the method.

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "aoplan/import/pose_file.hpp"
#include "aoplan/import/triangle_mesh.hpp"
#include "aoplan/model/model.hpp"

namespace aoplan::import {

struct MeshImportOptions {
    std::optional<double> tolerance;  // default: default_tolerance() of the model's size
    int directions = 6;               // 6 or 26
    std::string name;                 // the model's name
    // The physical set-up (DESIGN §11), written into the model when given: a direction name of
    // the set, and a part id or "largest" (the part whose mesh has the largest axis-aligned
    // bounding box by volume; a part whose id is "largest" is meant by its id).
    std::string gravity;
    std::string fixture;
    // Poses applied to the parts' meshes before anything else (an ASAP config.json; pose_file.hpp).
    std::vector<PoseFile> poses;
    std::size_t max_rays = std::size_t{1} << 22;  // per pair and direction (see SweepSettings)
};

struct PartMesh {
    std::string id;
    std::string file;  // written as the part's "mesh"; may be empty
    TriangleMesh mesh;
};

// Two parts that overlap by more than the tolerance: no translation shorter than `depth`
// separates them, as `point` shows (SurfaceOverlap in surface_distance.hpp).
struct PartOverlap {
    std::string first;
    std::string second;
    double depth = 0;
    std::array<double, 3> point{};
};

struct MeshImportReport {
    std::size_t parts = 0;
    std::size_t triangles = 0;            // after dropping degenerate ones
    std::size_t degenerate_triangles = 0; // dropped
    double size = 0;                      // the diagonal of the model's bounding box
    double tolerance = 0;
    bool tolerance_chosen = false;        // chosen from the size, not given
    std::size_t contacts = 0;
    std::size_t blocking_entries = 0;
    std::size_t pair_tests = 0;           // (pair, direction) sweeps actually rasterized
    std::size_t posed_parts = 0;          // meshes moved by a pose file
    bool fixture_largest = false;         // the fixture was chosen as the largest part
    double fixture_volume = 0;            // its bounding-box volume, when so chosen
    double read_seconds = 0;
    double contact_seconds = 0;
    double blocking_seconds = 0;
    // The parts in each connected component of the contact graph (one when connected).
    std::vector<std::vector<std::string>> components;
    // Pairs that overlap by more than the tolerance, the deepest first: the meshes are not in
    // assembled pose, or not at one scale, or really interpenetrate.
    std::vector<PartOverlap> overlaps;
    [[nodiscard]] double total_seconds() const { return read_seconds + contact_seconds + blocking_seconds; }
};

struct MeshImport {
    Model model;
    MeshImportReport report;
};

// The warnings about overlapping pairs, one a line (none when there are none): a line saying how
// many pairs overlap, then one per pair, the deepest `max_pairs`, then how many more there are.
[[nodiscard]] std::vector<std::string> overlap_warnings(const MeshImportReport& report, std::size_t max_pairs = 10);

// The tolerance used when none is given: 0.2% of the diagonal of the model's bounding box.
[[nodiscard]] double default_tolerance(double size);
// The least tolerance, as a fraction of the model's size: below it import_meshes refuses.
inline constexpr double min_relative_tolerance = 1e-9;

// Meshes already in memory (part ids must be distinct and non-empty).
[[nodiscard]] MeshImport import_meshes(std::vector<PartMesh> parts, const MeshImportOptions& options);
// Mesh files: part ids are the file names without their extension.
[[nodiscard]] MeshImport import_mesh_files(const std::vector<std::string>& files, const MeshImportOptions& options);

}  // namespace aoplan::import
