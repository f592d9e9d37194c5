#pragma once
// Exact counts of solution trees and of sequences (linear orders of a tree's tasks), by one
// pass over the graph, never by enumerating (DESIGN §4, §7): in 128-bit integers, and again in
// big integers from the first count that does not fit.
//
// Sequences do not multiply like trees: a tree whose root task splits into halves with a and
// b tasks has C(a+b, a) interleavings of their orders. So each node keeps, for every task
// count k, the number of (tree, order) pairs with k tasks; when every tree of a node has the
// same number of tasks (full plans, reassembly) that is a single term.

#include <memory>
#include <vector>

#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/plan_counts.hpp"
#include "aoplan/search/solution_tree.hpp"

namespace aoplan {

// The linear orders of one tree's tasks: C(a+b, a) times the orders of the two halves.
[[nodiscard]] Count linear_orders(const SolutionTree& tree);
// Orders of several independent trees interleaved: the multinomial of their task counts times
// the product of their own orders.
[[nodiscard]] Count linear_orders(const std::vector<SolutionTree>& forest);

class TreeCounter {
public:
    explicit TreeCounter(SearchSpace& space);
    ~TreeCounter();
    TreeCounter(const TreeCounter& other);
    TreeCounter(TreeCounter&& other) noexcept;

    [[nodiscard]] TreeCounts count(NodeId n);

private:
    // What has been counted, per node: in 128-bit numbers until one overflows, then in GMP
    // (src/search/tree_counter.cpp). Made on the first count, so that a counter costs nothing before.
    struct Tallies;

    SearchSpace& space_;
    std::unique_ptr<Tallies> tallies_;
};

}  // namespace aoplan
