#pragma once
// Whether points lie inside the solid that a triangle mesh bounds, by the parity of the
// surface's crossings along rays from the point in 26 fixed directions that together span space
// (those of a cube's faces, edges and corners from its middle, turned so that none lies along
// an axis or a diagonal). The answer is "inside" only when every ray crosses the surface an odd
// number of times and none passes near a triangle's edge or starts on the surface; every doubt
// is "not inside". A ray that meets the surface exactly twice at each depth where it meets it at
// all (a double-sided mesh: every face given twice, once each way round) counts the depths
// instead.
//
// For a closed surface (any number of closed pieces whose insides do not overlap, or such a
// surface given double-sided) this is exact away from the surface; pieces that overlap each
// other may make a point inside read as not inside. A surface with holes is read as the solid it
// would bound with its holes closed, as far as the rays can tell: a point is inside only if no
// ray leaves through a hole. So the hollow of a tube open at both ends is inside it where no
// ray reaches an end (as it should be where the tube is the open mesh of a solid leg, and as it
// should not be where the tube is hollow).

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "aoplan/import/triangle_mesh.hpp"

namespace aoplan::import {

class InsideTest {
public:
    // The mesh must outlive the test.
    explicit InsideTest(const TriangleMesh& mesh);

    // With a clearance, also false when a ray meets the surface within that distance of the
    // point (the point is then that close to the surface).
    [[nodiscard]] bool inside(const Eigen::Vector3d& point, double clearance = 0) const;

private:
    // The mesh seen along one ray direction: vertices as (u, v, s), s along the ray, and a
    // bounding-volume hierarchy of the triangles' (u, v) boxes.
    struct Node {
        Eigen::AlignedBox2d box;
        std::uint32_t first = 0, count = 0;  // a leaf's triangles in `order`
        std::uint32_t left = 0, right = 0;   // an inner node's children (count == 0)
    };
    struct View {
        Eigen::Matrix3d frame;  // rows u, v, s
        std::vector<Eigen::Vector3d> points;
        std::vector<Node> nodes;
        std::vector<std::uint32_t> order;
        std::vector<Eigen::AlignedBox2d> boxes;  // of the triangles, in `order`
    };
    enum class Crossings { even, odd, unsure, near };

    // The view along directions_[k], made when first needed (so that an instance is not for
    // use by several threads at once).
    const View& view(std::size_t k) const;
    void build(View& view, std::uint32_t first, std::uint32_t count, const std::vector<Eigen::AlignedBox2d>& boxes) const;
    // `hits` is scratch space: the depths where the ray crosses the surface.
    [[nodiscard]] Crossings crossings(const View& view, const Eigen::Vector3d& point, double clearance,
                                      std::vector<double>& hits) const;

    const TriangleMesh& mesh_;
    double epsilon_ = 0;  // a length below which two depths along a ray are taken as equal
    std::vector<Eigen::Vector3d> directions_;
    mutable std::vector<std::unique_ptr<View>> views_;
};

}  // namespace aoplan::import
