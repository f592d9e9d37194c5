#include "aoplan/import/inside_test.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

namespace aoplan::import {
namespace {

// Barycentric coordinates within this of 0 put the ray on a triangle's edge.
constexpr double edge_slack = 1e-9;
constexpr std::uint32_t leaf_size = 4;

double cross2(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The ray directions: the 26 of a cube's faces, edges and corners seen from its middle (they
// span space: every plane through the point has several strictly on each side), turned by a
// fixed rotation so that none is parallel to an axis or to a diagonal of a face or of the cube.
std::vector<Eigen::Vector3d> ray_directions() {
    const Eigen::Matrix3d turn = (Eigen::AngleAxisd(0.5236, Eigen::Vector3d(0.2673, 0.5345, 0.8018).normalized()) *
                                  Eigen::AngleAxisd(0.3927, Eigen::Vector3d::UnitX()))
                                     .toRotationMatrix();
    std::vector<Eigen::Vector3d> out;
    // Corners first: they are spread farthest apart, so that a point outside is told early.
    for (int pass = 3; pass >= 1; --pass)
        for (int x = -1; x <= 1; ++x)
            for (int y = -1; y <= 1; ++y)
                for (int z = -1; z <= 1; ++z)
                    if (std::abs(x) + std::abs(y) + std::abs(z) == pass) out.push_back(turn * Eigen::Vector3d(x, y, z).normalized());
    return out;
}

}  // namespace

InsideTest::InsideTest(const TriangleMesh& mesh) : mesh_(mesh), directions_(ray_directions()), views_(directions_.size()) {
    const Eigen::AlignedBox3d bounds = mesh.bounds();
    epsilon_ = 1e-9 * (bounds.isEmpty() ? 1.0 : std::max(bounds.diagonal().norm(), 1e-300));
}

const InsideTest::View& InsideTest::view(std::size_t k) const {
    if (views_[k]) return *views_[k];
    auto made = std::make_unique<View>();
    View& view = *made;
    const Eigen::Vector3d& s = directions_[k];
    const Eigen::Vector3d u = s.unitOrthogonal(), v = s.cross(u);
    view.frame.row(0) = u.transpose();
    view.frame.row(1) = v.transpose();
    view.frame.row(2) = s.transpose();
    view.points.reserve(mesh_.vertices.size());
    for (const Eigen::Vector3d& p : mesh_.vertices) view.points.push_back(view.frame * p);
    std::vector<Eigen::AlignedBox2d> boxes;
    boxes.reserve(mesh_.triangles.size());
    for (const auto& t : mesh_.triangles) {
        Eigen::AlignedBox2d b;
        for (auto c : t) b.extend(view.points[c].head<2>());
        boxes.push_back(b);
    }
    view.order.resize(mesh_.triangles.size());
    for (std::uint32_t t = 0; t < view.order.size(); ++t) view.order[t] = t;
    if (!view.order.empty()) build(view, 0, static_cast<std::uint32_t>(view.order.size()), boxes);
    view.boxes.reserve(view.order.size());
    for (std::uint32_t t : view.order) view.boxes.push_back(boxes[t]);
    views_[k] = std::move(made);
    return *views_[k];
}

void InsideTest::build(View& view, std::uint32_t first, std::uint32_t count, const std::vector<Eigen::AlignedBox2d>& boxes) const {
    const auto at = static_cast<std::uint32_t>(view.nodes.size());
    view.nodes.emplace_back();
    Eigen::AlignedBox2d box, centres;
    for (std::uint32_t k = first; k < first + count; ++k) {
        box.extend(boxes[view.order[k]]);
        centres.extend(boxes[view.order[k]].center());
    }
    view.nodes[at].box = box;
    if (count <= leaf_size) {
        view.nodes[at].first = first;
        view.nodes[at].count = count;
        return;
    }
    const int axis = centres.sizes().x() >= centres.sizes().y() ? 0 : 1;
    const std::uint32_t half = count / 2;
    const auto begin = view.order.begin() + first;
    std::nth_element(begin, begin + half, begin + count, [&](std::uint32_t a, std::uint32_t b) {
        return boxes[a].center()[axis] < boxes[b].center()[axis];
    });
    const auto left = static_cast<std::uint32_t>(view.nodes.size());
    build(view, first, half, boxes);
    const auto right = static_cast<std::uint32_t>(view.nodes.size());
    build(view, first + half, count - half, boxes);
    view.nodes[at].left = left;
    view.nodes[at].right = right;
}

InsideTest::Crossings InsideTest::crossings(const View& view, const Eigen::Vector3d& point, double clearance,
                                            std::vector<double>& hits) const {
    hits.clear();
    if (view.nodes.empty()) return Crossings::even;
    const Eigen::Vector3d q = view.frame * point;
    const Eigen::Vector2d c = q.head<2>();
    std::uint32_t stack[64];
    std::size_t top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = view.nodes[stack[--top]];
        // Grown a little, so that a ray on a box's edge still visits the triangles there.
        if ((node.box.min() - c).maxCoeff() > epsilon_ || (c - node.box.max()).maxCoeff() > epsilon_) continue;
        if (node.count == 0) {
            stack[top++] = node.left;
            stack[top++] = node.right;
            continue;
        }
        for (std::uint32_t k = node.first; k < node.first + node.count; ++k) {
            const Eigen::AlignedBox2d& tb = view.boxes[k];
            if ((tb.min() - c).maxCoeff() > epsilon_ || (c - tb.max()).maxCoeff() > epsilon_) continue;
            const auto& t = mesh_.triangles[view.order[k]];
            const Eigen::Vector3d &q0 = view.points[t[0]], &q1 = view.points[t[1]], &q2 = view.points[t[2]];
            const Eigen::Vector2d p0 = q0.head<2>(), p1 = q1.head<2>(), p2 = q2.head<2>();
            const double area2 = cross2(p1 - p0, p2 - p0);
            const double scale = std::max({(p1 - p0).squaredNorm(), (p2 - p0).squaredNorm(), (p2 - p1).squaredNorm()});
            if (std::abs(area2) <= 1e-12 * scale) {
                // Seen edge on: whether the ray meets it cannot be told; doubt if it may.
                Eigen::AlignedBox2d b;
                b.extend(p0).extend(p1).extend(p2);
                if ((b.min() - c).maxCoeff() <= epsilon_ && (c - b.max()).maxCoeff() <= epsilon_ &&
                    std::max({q0.z(), q1.z(), q2.z()}) >= q.z() - epsilon_)
                    return Crossings::unsure;
                continue;
            }
            const double w0 = cross2(p2 - p1, c - p1) / area2;
            const double w1 = cross2(p0 - p2, c - p2) / area2;
            const double w2 = 1.0 - w0 - w1;
            const double least = std::min({w0, w1, w2});
            if (least < -edge_slack) continue;
            const double s = w0 * q0.z() + w1 * q1.z() + w2 * q2.z();
            if (s < q.z() - epsilon_) continue;  // behind the point
            if (least <= edge_slack || s <= q.z() + epsilon_) return Crossings::unsure;  // on an edge, or on the surface
            if (s <= q.z() + clearance) return Crossings::near;
            hits.push_back(s);
        }
    }
    if (hits.size() % 2 == 1) return Crossings::odd;
    // A surface given twice over, once each way round (as double-sided meshes are), is crossed
    // twice at each depth: then the depths decide.
    std::sort(hits.begin(), hits.end());
    std::size_t depths = 0;
    for (std::size_t k = 0; k < hits.size(); k += 2) {
        if (hits[k + 1] - hits[k] > epsilon_ || (k + 2 < hits.size() && hits[k + 2] - hits[k + 1] <= epsilon_)) return Crossings::even;
        ++depths;
    }
    return depths % 2 == 1 ? Crossings::odd : Crossings::even;
}

bool InsideTest::inside(const Eigen::Vector3d& point, double clearance) const {
    std::vector<double> hits;
    for (std::size_t k = 0; k < directions_.size(); ++k)
        if (crossings(view(k), point, clearance, hits) != Crossings::odd) return false;
    return true;
}

}  // namespace aoplan::import
