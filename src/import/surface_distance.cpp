#include "aoplan/import/surface_distance.hpp"

#include <memory>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

namespace aoplan::import {
namespace {

using Bvh = fcl::BVHModel<fcl::OBBRSSd>;

std::unique_ptr<fcl::CollisionObjectd> collision_object(const TriangleMesh& mesh) {
    auto model = std::make_shared<Bvh>();
    std::vector<fcl::Triangle> triangles;
    triangles.reserve(mesh.triangles.size());
    for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
    model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(mesh.vertices.size()));
    model->addSubModel(mesh.vertices, triangles);
    model->endModel();
    auto object = std::make_unique<fcl::CollisionObjectd>(model);
    object->computeAABB();
    return object;
}

double box_gap(const Eigen::AlignedBox3d& a, const Eigen::AlignedBox3d& b) {
    const Eigen::Vector3d gap = (a.min() - b.max()).cwiseMax(b.min() - a.max()).cwiseMax(0.0);
    return gap.norm();
}

}  // namespace

std::vector<SurfaceProximity> near_pairs(const std::vector<TriangleMesh>& meshes, double reach) {
    std::vector<Eigen::AlignedBox3d> boxes;
    for (const TriangleMesh& m : meshes) boxes.push_back(m.bounds());
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects(meshes.size());
    auto object = [&](std::size_t k) -> const fcl::CollisionObjectd* {
        if (!objects[k]) objects[k] = collision_object(meshes[k]);
        return objects[k].get();
    };
    std::vector<SurfaceProximity> out;
    for (std::size_t i = 0; i < meshes.size(); ++i)
        for (std::size_t j = i + 1; j < meshes.size(); ++j) {
            if (box_gap(boxes[i], boxes[j]) > reach) continue;
            fcl::CollisionRequestd crequest;
            fcl::CollisionResultd cresult;
            if (fcl::collide(object(i), object(j), crequest, cresult) > 0 || cresult.isCollision()) {
                out.push_back({i, j, 0.0});
                continue;
            }
            fcl::DistanceRequestd drequest;
            fcl::DistanceResultd dresult;
            const double d = fcl::distance(object(i), object(j), drequest, dresult);
            if (d <= reach) out.push_back({i, j, std::max(d, 0.0)});
        }
    return out;
}

}  // namespace aoplan::import
