#include "aoplan/import/triangle_mesh.hpp"

#include <fmt/format.h>

namespace aoplan::import {

Eigen::AlignedBox3d TriangleMesh::bounds() const {
    Eigen::AlignedBox3d box;
    for (const auto& t : triangles)
        for (auto v : t) box.extend(vertices[v]);
    return box;
}

std::size_t remove_degenerate_triangles(TriangleMesh& mesh, double min_area) {
    std::size_t kept = 0;
    for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d& a = mesh.vertices[t[0]];
        const double area = 0.5 * (mesh.vertices[t[1]] - a).cross(mesh.vertices[t[2]] - a).norm();
        if (t[0] != t[1] && t[1] != t[2] && t[0] != t[2] && area > min_area) mesh.triangles[kept++] = t;
    }
    const std::size_t dropped = mesh.triangles.size() - kept;
    mesh.triangles.resize(kept);
    return dropped;
}

void append_box(TriangleMesh& mesh, const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    const auto base = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int k = 0; k < 8; ++k)
        mesh.vertices.emplace_back((k & 1) ? hi.x() : lo.x(), (k & 2) ? hi.y() : lo.y(), (k & 4) ? hi.z() : lo.z());
    // Corner k has bit 0 for x, bit 1 for y, bit 2 for z. Two triangles a face, outward.
    static constexpr std::uint32_t faces[12][3] = {{0, 2, 1}, {1, 2, 3}, {4, 5, 6}, {5, 7, 6},   // -z, +z
                                                   {0, 1, 4}, {1, 5, 4}, {2, 6, 3}, {3, 6, 7},   // -y, +y
                                                   {0, 4, 2}, {2, 4, 6}, {1, 3, 5}, {3, 7, 5}};  // -x, +x
    for (const auto& f : faces) mesh.triangles.push_back({base + f[0], base + f[1], base + f[2]});
}

TriangleMesh box_mesh(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
    TriangleMesh m;
    append_box(m, lo, hi);
    return m;
}

void write_obj(std::ostream& out, const TriangleMesh& mesh) {
    for (const auto& v : mesh.vertices) out << fmt::format("v {:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
    for (const auto& t : mesh.triangles) out << fmt::format("f {} {} {}\n", t[0] + 1, t[1] + 1, t[2] + 1);
}

}  // namespace aoplan::import
