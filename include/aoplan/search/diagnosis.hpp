#pragma once
// Why there is no plan, in words a user can act on: where every way through the graph ends,
// and, there, which attachment, requirement or blocking stops each split.

#include <string>

#include "aoplan/graph/search_space.hpp"

namespace aoplan {

// Lines (each ending in '\n') explaining why `root` has no solution tree in `space`. Looks at
// the unsolvable nodes reachable from the root and reports those with no task at all.
[[nodiscard]] std::string explain_no_solution(SearchSpace& space, NodeId root, std::size_t max_dead_ends = 3,
                                              std::size_t max_splits = 8);

}  // namespace aoplan
