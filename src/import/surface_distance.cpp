#include "aoplan/import/surface_distance.hpp"

#include <algorithm>
#include <memory>
#include <utility>

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/collision_object.h>
#include <fcl/narrowphase/distance.h>

#include "aoplan/import/inside_test.hpp"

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

// The number of points deeper than the tolerance after which the search of a pair stops.
constexpr std::size_t max_witnesses = 16;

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

std::vector<SurfaceOverlap> deep_overlaps(const std::vector<TriangleMesh>& meshes, double tolerance) {
    const std::size_t n = meshes.size();
    std::vector<Eigen::AlignedBox3d> boxes;
    for (const TriangleMesh& m : meshes) boxes.push_back(m.bounds());
    // The points of each surface that are tried: its vertices and its triangles' centroids.
    std::vector<std::vector<Eigen::Vector3d>> samples(n);
    for (std::size_t k = 0; k < n; ++k) {
        const TriangleMesh& m = meshes[k];
        std::vector<char> used(m.vertices.size(), 0);
        for (const auto& t : m.triangles) {
            samples[k].push_back((m.vertices[t[0]] + m.vertices[t[1]] + m.vertices[t[2]]) / 3.0);
            for (auto v : t) used[v] = 1;
        }
        for (std::size_t v = 0; v < m.vertices.size(); ++v)
            if (used[v]) samples[k].push_back(m.vertices[v]);
    }
    std::vector<std::unique_ptr<InsideTest>> tests(n);
    auto inside = [&](std::size_t k, const Eigen::Vector3d& p, double clearance) {
        if (!tests[k]) tests[k] = std::make_unique<InsideTest>(meshes[k]);
        return tests[k]->inside(p, clearance);
    };
    std::vector<std::unique_ptr<fcl::CollisionObjectd>> objects(n);
    fcl::CollisionObjectd point(std::make_shared<fcl::Sphered>(0.0));
    auto surface_distance = [&](std::size_t k, const Eigen::Vector3d& p) {
        if (!objects[k]) objects[k] = collision_object(meshes[k]);
        point.setTranslation(p);
        point.computeAABB();
        fcl::DistanceRequestd request;
        fcl::DistanceResultd result;
        return fcl::distance(&point, objects[k].get(), request, result);
    };

    std::vector<SurfaceOverlap> out;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = i + 1; j < n; ++j) {
            if (!boxes[i].intersects(boxes[j])) continue;
            SurfaceOverlap best{i, j, 0.0, Eigen::Vector3d::Zero()};
            std::size_t witnesses = 0;
            auto consider = [&](const Eigen::Vector3d& p, double depth) {
                if (depth <= tolerance) return;
                ++witnesses;
                if (depth > best.depth) best = {i, j, depth, p};
            };
            // The middle of either part's box, when it is inside both (two copies of a part in
            // one place have no surface point inside the other).
            for (auto [own, other] : {std::pair{i, j}, std::pair{j, i}}) {
                // Asked of the other part first: the middle of a part's own box is often inside it.
                const Eigen::Vector3d c = boxes[own].center();
                if (inside(other, c, 0) && inside(own, c, 0)) consider(c, surface_distance(i, c) + surface_distance(j, c));
            }
            // Points of one part's surface inside the other.
            for (auto [inner, outer] : {std::pair{i, j}, std::pair{j, i}}) {
                // Only points this far inside the outer part's box can be that deep inside it.
                const Eigen::AlignedBox3d core(boxes[outer].min().array() + tolerance, boxes[outer].max().array() - tolerance);
                if (core.isEmpty() || !core.intersects(boxes[inner])) continue;
                for (const Eigen::Vector3d& p : samples[inner]) {
                    if (witnesses >= max_witnesses) break;
                    if (core.contains(p) && inside(outer, p, tolerance)) consider(p, surface_distance(outer, p));
                }
            }
            if (best.depth > 0) out.push_back(best);
        }
    std::stable_sort(out.begin(), out.end(), [](const SurfaceOverlap& a, const SurfaceOverlap& b) { return a.depth > b.depth; });
    return out;
}

}  // namespace aoplan::import
