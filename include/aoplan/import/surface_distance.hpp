#pragma once
// How close the parts' surfaces come, pair by pair: FCL collision and distance queries over
// bounding-volume hierarchies (OBB + RSS) of the triangles. Pairs whose bounding boxes are
// farther apart than the reach are not measured.

#include <cstddef>
#include <vector>

#include "aoplan/import/triangle_mesh.hpp"

namespace aoplan::import {

struct SurfaceProximity {
    std::size_t first = 0;   // first < second
    std::size_t second = 0;
    double distance = 0;     // 0 when the surfaces cross
};

// Every pair whose surfaces come within `reach`, in (first, second) order.
[[nodiscard]] std::vector<SurfaceProximity> near_pairs(const std::vector<TriangleMesh>& meshes, double reach);

}  // namespace aoplan::import
