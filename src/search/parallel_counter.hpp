#pragma once
// count_full_graph on several threads (src/search/parallel_counter.cpp). Internal to the library.

#include <cstddef>

#include "aoplan/search/graph_counter.hpp"

namespace aoplan::detail {

// The same counts as the one-thread pass, for `threads` >= 2.
[[nodiscard]] GraphCounts count_full_graph_in_parallel(const Feasibility& feasibility, Mode mode, std::size_t threads);

}  // namespace aoplan::detail
