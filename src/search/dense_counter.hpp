#pragma once
// count_full_graph for products of up to 20 parts (src/search/dense_counter.cpp): every subset
// of the parts is an array index, and the graph is counted in two sweeps by size instead of a
// recursion, on the settings' threads. Internal to the library.

#include <cstddef>

#include "aoplan/search/graph_counter.hpp"

namespace aoplan::detail {

inline constexpr std::size_t max_dense_parts = 20;

// Whether the dense pass counts this product: at most max_dense_parts parts, and its tables
// (dense_counter_bytes) within the settings' memory limit.
[[nodiscard]] bool dense_counting_fits(const Feasibility& feasibility);
// Bytes of the dense pass's index of every subset (its other tables grow with the nodes, as
// counted_node_bytes says, and its stored tasks with `stored_bytes` below).
[[nodiscard]] std::size_t dense_counter_bytes(std::size_t parts);

// Bytes of stored tasks at most (8 a task; and at most half of what the settings' memory
// limit leaves after the index): the nodes whose tasks find no room find them again.
inline constexpr std::size_t dense_stored_bytes = std::size_t{256} << 20;

// The counts and dead ends of the depth-first passes (graph_counter.cpp, parallel_counter.cpp),
// on feasibility.graph_settings().threads threads, under the same limits.
[[nodiscard]] GraphCounts count_full_graph_densely(const Feasibility& feasibility, Mode mode,
                                                  std::size_t stored_bytes = dense_stored_bytes);

}  // namespace aoplan::detail
