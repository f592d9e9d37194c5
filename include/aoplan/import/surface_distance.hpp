#pragma once
// How close the parts' surfaces come, pair by pair: FCL collision and distance queries over
// bounding-volume hierarchies (OBB + RSS) of the triangles. Pairs whose bounding boxes are
// farther apart than the reach are not measured. And how deep parts overlap, where they do.

#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "aoplan/import/triangle_mesh.hpp"

namespace aoplan::import {

struct SurfaceProximity {
    std::size_t first = 0;   // first < second
    std::size_t second = 0;
    double distance = 0;     // 0 when the surfaces cross
};

// Every pair whose surfaces come within `reach`, in (first, second) order.
[[nodiscard]] std::vector<SurfaceProximity> near_pairs(const std::vector<TriangleMesh>& meshes, double reach);

// Two parts whose solids overlap: no translation of either shorter than `depth` separates
// them (a lower bound of their penetration depth), as the point shows. Either the point is on
// the surface of one part and `depth` inside the other (its distance to that part's surface: a
// ball of that radius around it lies inside), or it is inside both and `depth` is the sum of
// its distances to the two surfaces.
struct SurfaceOverlap {
    std::size_t first = 0;  // first < second
    std::size_t second = 0;
    double depth = 0;
    Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

// The pairs that overlap by more than `tolerance`, found at the points tried (docs/IMPORT.md):
// the middle of each part's bounding box, if inside both, and each part's vertices and triangle
// centroids inside the other part's box; "inside" is InsideTest's answer (with the tolerance as
// clearance). Each pair comes with the deepest of the first 16 points found deeper than the
// tolerance; the deepest pairs come first, pairs of equal depth in index order.
[[nodiscard]] std::vector<SurfaceOverlap> deep_overlaps(const std::vector<TriangleMesh>& meshes, double tolerance);

}  // namespace aoplan::import
