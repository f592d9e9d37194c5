#pragma once
// Hand-built geometry for the mesh-import tests: parts made of axis-aligned boxes, and the
// exact blocking relation of such parts computed from the box coordinates alone; queries on
// imported models.

#include <array>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/search_space.hpp"
#include "aoplan/import/direction_set.hpp"
#include "aoplan/import/interference_matrices.hpp"
#include "aoplan/import/mesh_import.hpp"
#include "aoplan/import/triangle_mesh.hpp"
#include "aoplan/search/tree_counter.hpp"

namespace aoplan::testing {

struct Box {
    Eigen::Vector3d lo, hi;
};

inline import::PartMesh part(const std::string& id, const std::vector<Box>& boxes) {
    import::PartMesh p{id, "", {}};
    for (const Box& b : boxes) import::append_box(p.mesh, b.lo, b.hi);
    return p;
}

// Imports hand-built parts with a given tolerance and direction set.
inline import::MeshImport import_parts(std::vector<import::PartMesh> parts, double tolerance = 0.05, int directions = 6) {
    import::MeshImportOptions o;
    o.tolerance = tolerance;
    o.directions = directions;
    return import::import_meshes(std::move(parts), o);
}

// A block with a blind hole [1,2]^2 x [1,3] in it: five boxes that touch.
inline std::vector<Box> holed_block() {
    return {{Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(3, 3, 1)}, {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 3, 3)},
            {Eigen::Vector3d(2, 0, 1), Eigen::Vector3d(3, 3, 3)}, {Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(2, 1, 3)},
            {Eigen::Vector3d(1, 2, 1), Eigen::Vector3d(2, 3, 3)}};
}

// Box a translated along d (any length, t > 0) has interior points in common with box b.
inline bool box_blocked(const Box& a, const Box& b, const Eigen::Vector3d& d) {
    double lower = 0, upper = 1e300;
    for (int k = 0; k < 3; ++k) {
        const double lo = b.lo[k] - a.hi[k], hi = b.hi[k] - a.lo[k];  // t d_k must lie in (lo, hi)
        if (d[k] == 0) {
            if (!(lo < 0 && 0 < hi)) return false;
            continue;
        }
        double t0 = lo / d[k], t1 = hi / d[k];
        if (t0 > t1) std::swap(t0, t1);
        lower = std::max(lower, t0);
        upper = std::min(upper, t1);
    }
    return lower < upper;
}

inline bool parts_blocked(const std::vector<Box>& a, const std::vector<Box>& b, const Eigen::Vector3d& d) {
    for (const Box& x : a)
        for (const Box& y : b)
            if (box_blocked(x, y, d)) return true;
    return false;
}

inline bool boxes_touch(const Box& a, const Box& b) {
    for (int k = 0; k < 3; ++k)
        if (a.hi[k] < b.lo[k] || b.hi[k] < a.lo[k]) return false;
    return true;
}

// Whether the model says part a translated along the named direction collides with part b.
inline bool blocked(const Model& m, const std::string& a, const std::string& b, const std::string& direction) {
    const auto rel = import::blocking_relation(m);
    const std::size_t n = m.part_count();
    return rel.at(*m.find_direction(direction))[*m.find_part(a) * n + *m.find_part(b)] != 0;
}

// The directions along which a can leave b, as names.
inline std::vector<std::string> free_of(const Model& m, const std::string& a, const std::string& b) {
    std::vector<std::string> out;
    for (const Direction& d : m.directions)
        if (!blocked(m, a, b, d.name)) out.push_back(d.name);
    return out;
}

inline bool in_contact(const Model& m, const std::string& a, const std::string& b) {
    const PartIndex i = *m.find_part(a), j = *m.find_part(b);
    for (const Contact& c : m.contacts)
        if ((c.first == i && c.second == j) || (c.first == j && c.second == i)) return true;
    return false;
}

// A direction's vector with integer components (the axes and cube diagonals), for exact
// reference computations.
inline Eigen::Vector3d integer_vector(const Direction& d) {
    Eigen::Vector3d v;
    for (int k = 0; k < 3; ++k) v[k] = d.vector[static_cast<std::size_t>(k)] > 1e-9 ? 1 : d.vector[static_cast<std::size_t>(k)] < -1e-9 ? -1 : 0;
    return v;
}

// Full disassembly plans of an imported model: trees and sequences down to single parts.
inline TreeCounts disassembly_counts(const Model& m) {
    Feasibility f(m, std::nullopt);
    AndOrGraph graph(f, Mode::disassembly);
    graph.expand_all();
    SinglePartGoals goals;
    SearchSpace space(graph, goals);
    return TreeCounter(space).count(graph.root());
}

}  // namespace aoplan::testing
