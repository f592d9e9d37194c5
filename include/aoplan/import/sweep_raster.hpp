#pragma once
// Whether translating one part along a direction, all the way out, collides with another,
// decided on a grid of rays parallel to the direction (docs/IMPORT.md explains why).
//
// Along each ray both parts' surfaces are hit at depths s (positions along the direction):
// inside triangles, and along triangle edges (so that faces seen edge on, and meshes with
// holes, still leave their trace). Part a moving along +d runs into part b when some hit p of
// a has b's surface ahead of it by more than the tolerance on every ray of p's 7x7
// neighbourhood (rays are half a tolerance apart): p moves into the inside of b's outline, not
// along its rim. The same is asked with the roles swapped (b's surface moving along -d into
// a), and either answer blocks. So surfaces in contact, and overlaps thinner than about the
// tolerance, never block motions that slide along them or leave them, while a motion into a
// contact is blocked by the part behind it.

#include <cstddef>
#include <vector>

#include <Eigen/Geometry>

#include "aoplan/import/triangle_mesh.hpp"

namespace aoplan::import {

struct SweepSettings {
    double tolerance = 0;
    // The most rays one pair is tested with; beyond that the rays are spread farther apart.
    std::size_t max_rays = std::size_t{1} << 22;
};

struct SweepVerdict {
    bool forward = false;   // a translated along +d collides with b
    bool backward = false;  // a translated along -d collides with b
    std::size_t rays = 0;   // the rays of the grid it was decided on (at most max_rays)
};

// All parts seen along one direction: their vertices in a frame (u, v, s) with s along it.
class SweepRaster {
public:
    SweepRaster(const std::vector<TriangleMesh>& meshes, const Eigen::Vector3d& direction);

    [[nodiscard]] SweepVerdict test(std::size_t a, std::size_t b, const SweepSettings& settings) const;

private:
    struct Projected {
        std::vector<Eigen::Vector3d> points;  // (u, v, s) of each vertex
        Eigen::AlignedBox2d box;              // of (u, v)
    };
    const std::vector<TriangleMesh>& meshes_;
    std::vector<Projected> projected_;
};

}  // namespace aoplan::import
