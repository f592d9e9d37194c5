#include "aoplan/report/mesh_thinning.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <unordered_map>

namespace aoplan {

namespace {

std::size_t triangles_of(const std::vector<ReportMesh>& meshes) {
    std::size_t n = 0;
    for (const ReportMesh& m : meshes) n += m.triangles.size() / 3;
    return n;
}

struct CellHash {
    std::size_t operator()(const std::array<std::int64_t, 3>& c) const {
        std::uint64_t h = 1469598103934665603ull;
        for (std::int64_t v : c) h = (h ^ static_cast<std::uint64_t>(v)) * 1099511628211ull;
        return static_cast<std::size_t>(h);
    }
};

}  // namespace

ReportMesh cluster_vertices(const ReportMesh& mesh, const float origin[3], double cell) {
    ReportMesh out;
    std::unordered_map<std::array<std::int64_t, 3>, std::uint32_t, CellHash> cells;
    std::vector<std::uint32_t> merged(mesh.positions.size() / 3);
    std::vector<double> sums;  // per new vertex: x y z and the count, for the cell's mean
    for (std::size_t v = 0; v < merged.size(); ++v) {
        std::array<std::int64_t, 3> key{};
        for (int k = 0; k < 3; ++k)
            key[k] = static_cast<std::int64_t>(std::floor((mesh.positions[3 * v + k] - origin[k]) / cell));
        auto [it, added] = cells.try_emplace(key, static_cast<std::uint32_t>(sums.size() / 4));
        if (added) sums.insert(sums.end(), {0, 0, 0, 0});
        double* s = &sums[4 * it->second];
        for (int k = 0; k < 3; ++k) s[k] += mesh.positions[3 * v + k];
        s[3] += 1;
        merged[v] = it->second;
    }
    for (std::size_t v = 0; v < sums.size(); v += 4)
        for (int k = 0; k < 3; ++k) out.positions.push_back(static_cast<float>(sums[v + k] / sums[v + 3]));
    for (std::size_t t = 0; t + 2 < mesh.triangles.size(); t += 3) {
        const std::uint32_t a = merged[mesh.triangles[t]], b = merged[mesh.triangles[t + 1]], c = merged[mesh.triangles[t + 2]];
        if (a == b || b == c || a == c) continue;
        out.triangles.insert(out.triangles.end(), {a, b, c});
    }
    return out;
}

double thin_meshes(std::vector<ReportMesh>& meshes, std::size_t max_triangles) {
    if (triangles_of(meshes) <= max_triangles) return 0;
    float lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
        lo[k] = std::numeric_limits<float>::max();
        hi[k] = std::numeric_limits<float>::lowest();
    }
    for (const ReportMesh& m : meshes)
        for (std::size_t v = 0; v + 2 < m.positions.size(); v += 3)
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], m.positions[v + k]);
                hi[k] = std::max(hi[k], m.positions[v + k]);
            }
    const double size = std::max({double(hi[0]) - lo[0], double(hi[1]) - lo[1], double(hi[2]) - lo[2]});
    if (!(size > 0)) return 0;
    // From fine to coarse: the first grid whose meshes fit. Each try costs one pass over the
    // vertices, and the cell doubles, so a few tries at most.
    for (double cell = size / 4096; cell <= size; cell *= 2) {
        std::vector<ReportMesh> thinned;
        for (const ReportMesh& m : meshes) thinned.push_back(cluster_vertices(m, lo, cell));
        if (triangles_of(thinned) <= max_triangles || cell * 2 > size) {
            meshes = std::move(thinned);
            return cell;
        }
    }
    return 0;
}

}  // namespace aoplan
