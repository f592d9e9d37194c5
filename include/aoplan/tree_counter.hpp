#pragma once
// Exact counts of solution trees and of sequences (linear orders of a tree's tasks), by one
// pass over the graph with big integers, never by enumerating (DESIGN §4, §7).
//
// Sequences do not multiply like trees: a tree whose root task splits into halves with a and
// b tasks has C(a+b, a) interleavings of their orders. So each node keeps, for every task
// count k, the number of (tree, order) pairs with k tasks; when every tree of a node has the
// same number of tasks (full plans, reassembly) that is a single term.

#include <cstddef>
#include <deque>
#include <vector>

#include <gmpxx.h>

#include "aoplan/search_space.hpp"
#include "aoplan/solution_tree.hpp"

namespace aoplan {

using Count = mpz_class;

struct TreeCounts {
    Count trees;
    Count sequences;
};

// The linear orders of one tree's tasks: C(a+b, a) times the orders of the two halves.
[[nodiscard]] Count linear_orders(const SolutionTree& tree);
// Orders of several independent trees interleaved: the multinomial of their task counts times
// the product of their own orders.
[[nodiscard]] Count linear_orders(const std::vector<SolutionTree>& forest);

class TreeCounter {
public:
    explicit TreeCounter(SearchSpace& space) : space_(space) {}

    [[nodiscard]] TreeCounts count(NodeId n);

private:
    struct Tally {
        bool done = false;
        Count trees;
        std::size_t min_tasks = 0;       // orders_by_tasks[i] counts trees of min_tasks + i tasks
        std::vector<Count> orders_by_tasks;
    };
    const Tally& tally(NodeId n);

    SearchSpace& space_;
    std::deque<Tally> tallies_;  // a deque: growing it keeps references to tallies valid
};

}  // namespace aoplan
