#pragma once
// A part's surface as triangles in the assembled pose, in the model's frame. Nothing is
// assumed of it: it may be open, have several pieces, or touch itself.

#include <array>
#include <cstdint>
#include <ostream>
#include <vector>

#include <Eigen/Geometry>

namespace aoplan::import {

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;

    [[nodiscard]] std::size_t triangle_count() const { return triangles.size(); }
    [[nodiscard]] Eigen::AlignedBox3d bounds() const;
    [[nodiscard]] Eigen::Vector3d corner(std::size_t triangle, std::size_t k) const {
        return vertices[triangles[triangle][k]];
    }
};

// Drops triangles whose area is at most `min_area` (repeated or collinear corners); returns how
// many were dropped.
std::size_t remove_degenerate_triangles(TriangleMesh& mesh, double min_area);

// Appends a closed axis-aligned box [lo, hi] (12 triangles, outward winding).
void append_box(TriangleMesh& mesh, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
[[nodiscard]] TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);

// Wavefront OBJ text (v and f lines).
void write_obj(std::ostream& out, const TriangleMesh& mesh);

}  // namespace aoplan::import
