#include "aoplan/import/direction_set.hpp"

#include <array>
#include <cmath>
#include <string>

#include "aoplan/errors.hpp"

namespace aoplan::import {
namespace {

Direction make(const std::array<int, 3>& c) {
    static constexpr const char* axes[] = {"x", "y", "z"};
    Direction d;
    double norm = 0;
    for (std::size_t k = 0; k < 3; ++k) {
        if (c[k] != 0) d.name += std::string(c[k] > 0 ? "+" : "-") + axes[k];
        norm += c[k] * c[k];
    }
    norm = std::sqrt(norm);
    for (std::size_t k = 0; k < 3; ++k) d.vector[k] = c[k] / norm;
    return d;
}

}  // namespace

std::vector<Direction> axis_directions() {
    std::vector<Direction> out;
    for (std::size_t k = 0; k < 3; ++k)
        for (int sign : {1, -1}) {
            std::array<int, 3> c{0, 0, 0};
            c[k] = sign;
            out.push_back(make(c));
        }
    return out;
}

std::vector<Direction> cube_directions() {
    std::vector<Direction> out = axis_directions();
    // Edge diagonals (two non-zero components), then corner diagonals (three); each followed by
    // its opposite.
    for (int nonzero : {2, 3})
        for (int x = 1; x >= -1; --x)
            for (int y = 1; y >= -1; --y)
                for (int z = 1; z >= -1; --z) {
                    const std::array<int, 3> c{x, y, z};
                    const int count = (x != 0) + (y != 0) + (z != 0);
                    if (count != nonzero) continue;
                    // Take each line once, by its first non-zero component being positive.
                    const int first = x != 0 ? x : y != 0 ? y : z;
                    if (first < 0) continue;
                    out.push_back(make(c));
                    out.push_back(make({-x, -y, -z}));
                }
    return out;
}

std::vector<Direction> direction_set(int count) {
    if (count == 6) return axis_directions();
    if (count == 26) return cube_directions();
    throw InputError("command line", "--directions", "expected 6 or 26 directions, not " + std::to_string(count));
}

std::vector<DirectionIndex> opposites(const std::vector<Direction>& directions) {
    std::vector<DirectionIndex> out(directions.size(), 0);
    for (DirectionIndex a = 0; a < directions.size(); ++a) {
        bool found = false;
        for (DirectionIndex b = 0; b < directions.size() && !found; ++b) {
            double err = 0;
            for (std::size_t k = 0; k < 3; ++k) err += std::abs(directions[a].vector[k] + directions[b].vector[k]);
            if (err < 1e-9) {
                out[a] = b;
                found = true;
            }
        }
        if (!found) throw InputError("", "/directions", "direction \"" + directions[a].name + "\" has no opposite");
    }
    return out;
}

bool is_default_direction_set(const std::vector<Direction>& directions) {
    const auto axes = axis_directions();
    if (directions.size() != axes.size()) return false;
    for (std::size_t d = 0; d < axes.size(); ++d) {
        if (directions[d].name != axes[d].name) return false;
        for (std::size_t k = 0; k < 3; ++k)
            if (std::abs(directions[d].vector[k] - axes[d].vector[k]) > 1e-12) return false;
    }
    return true;
}

}  // namespace aoplan::import
