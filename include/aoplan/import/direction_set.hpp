#pragma once
// The translation directions an imported model uses: the six axis directions (DESIGN §2's
// default), or 26 (the axes, the 12 edge diagonals and the 8 corner diagonals of a cube).

#include <cstddef>
#include <vector>

#include "aoplan/model/model.hpp"

namespace aoplan::import {

// "+x", "-x", "+y", "-y", "+z", "-z": the default set of DESIGN §2, in that order.
[[nodiscard]] std::vector<Direction> axis_directions();
// The axes first, then "+x+y", "-x-y", … and "+x+y+z", "-x-y-z", …, each next to its opposite.
// Vectors are unit length.
[[nodiscard]] std::vector<Direction> cube_directions();
// 6 or 26; throws InputError for any other count.
[[nodiscard]] std::vector<Direction> direction_set(int count);

// opposite[d] is the index of -d in `directions`; throws InputError when one is missing.
[[nodiscard]] std::vector<DirectionIndex> opposites(const std::vector<Direction>& directions);

// The set equals axis_directions() (names and vectors, in order): a model file may omit it.
[[nodiscard]] bool is_default_direction_set(const std::vector<Direction>& directions);

}  // namespace aoplan::import
