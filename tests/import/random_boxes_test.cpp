// Random arrangements of axis-aligned boxes in contact: the imported blocking relation and
// contacts must equal, exactly, what the box coordinates say (geometry.hpp's reference), along
// the six axes and along all 26 directions; and no pair is said to overlap.

#include <random>

#include <gtest/gtest.h>

#include "import/geometry.hpp"

namespace {

using namespace aoplan;
using namespace aoplan::testing;
using V = Eigen::Vector3d;

bool overlaps(const Box& a, const Box& b) {
    for (int k = 0; k < 3; ++k)
        if (a.hi[k] <= b.lo[k] || b.hi[k] <= a.lo[k]) return false;
    return true;
}

// Each box touches an earlier one (on a face, an edge or a corner), on an integer grid.
std::vector<Box> arrangement(std::mt19937& rng, std::size_t n) {
    std::uniform_int_distribution<int> size(1, 3), axis(0, 2), side(0, 1);
    std::vector<Box> boxes{{V(0, 0, 0), V(size(rng), size(rng), size(rng))}};
    while (boxes.size() < n) {
        const Box& e = boxes[std::uniform_int_distribution<std::size_t>(0, boxes.size() - 1)(rng)];
        const V s(size(rng), size(rng), size(rng));
        const int k = axis(rng);
        Box b;
        for (int j = 0; j < 3; ++j) {
            if (j == k) {
                b.lo[j] = side(rng) ? e.hi[j] : e.lo[j] - s[j];
            } else {
                b.lo[j] = std::uniform_int_distribution<int>(static_cast<int>(e.lo[j] - s[j]), static_cast<int>(e.hi[j]))(rng);
            }
            b.hi[j] = b.lo[j] + s[j];
        }
        bool free = true;
        for (const Box& o : boxes) free = free && !overlaps(o, b);
        if (free) boxes.push_back(b);
    }
    return boxes;
}

void compare(std::uint32_t seed, int directions) {
    std::mt19937 rng(seed);
    const std::vector<Box> boxes = arrangement(rng, 6);
    std::vector<import::PartMesh> parts;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
        std::string id = "b";
        id += std::to_string(k);
        parts.push_back(part(id, {boxes[k]}));
    }
    import::MeshImportOptions o;
    o.tolerance = 0.1;
    o.directions = directions;
    const import::MeshImport r = import::import_meshes(std::move(parts), o);
    const Model& m = r.model;
    // Touching boxes never overlap.
    EXPECT_TRUE(r.report.overlaps.empty()) << "seed " << seed << ": " << r.report.overlaps.size() << " overlapping pairs";
    const auto rel = import::blocking_relation(m);
    const std::size_t n = boxes.size();
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j) {
            if (i == j) continue;
            if (i < j) {
                EXPECT_EQ(in_contact(m, m.parts[i].id, m.parts[j].id), boxes_touch(boxes[i], boxes[j]))
                    << "seed " << seed << " b" << i << " b" << j;
            }
            for (DirectionIndex d = 0; d < m.directions.size(); ++d)
                EXPECT_EQ(rel[d][i * n + j] != 0, box_blocked(boxes[i], boxes[j], integer_vector(m.directions[d])))
                    << "seed " << seed << ": b" << i << " along " << m.directions[d].name << " against b" << j;
        }
}

TEST(RandomBoxes, AxisDirectionsMatchTheReference) {
    for (std::uint32_t seed = 1; seed <= 20; ++seed) compare(seed, 6);
}

TEST(RandomBoxes, CubeDirectionsMatchTheReference) {
    for (std::uint32_t seed = 101; seed <= 110; ++seed) compare(seed, 26);
}

}  // namespace
