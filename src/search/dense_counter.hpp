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
// Bytes of the tables of the dense pass for a product of `parts` parts, before its stored tasks.
[[nodiscard]] std::size_t dense_counter_bytes(std::size_t parts);

// The counts and dead ends of the depth-first passes (graph_counter.cpp, parallel_counter.cpp),
// on feasibility.graph_settings().threads threads, under the same limits.
[[nodiscard]] GraphCounts count_full_graph_densely(const Feasibility& feasibility, Mode mode);

}  // namespace aoplan::detail
