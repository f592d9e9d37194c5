#pragma once
// SOLVE-ASSEMBLY / SOLVE-TASK as a lazy enumeration: next() hands out one solution tree at a
// time, in a fixed order, holding only the cursors of the current tree (one per vertex), so
// the millionth tree costs no memory for the 999,999 before it. The order: hyperarcs in graph
// order at each node, the second half's trees varying fastest.

#include <memory>
#include <optional>

#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/solution_tree.hpp"

namespace aoplan {

class TreeEnumerator {
public:
    TreeEnumerator(SearchSpace& space, NodeId root);
    ~TreeEnumerator();
    TreeEnumerator(TreeEnumerator&&) noexcept;
    TreeEnumerator& operator=(TreeEnumerator&&) noexcept;

    // The next solution tree, or nothing when all have been given.
    std::optional<SolutionTree> next();

private:
    struct Cursor;
    void start(Cursor& c);
    bool start_arcs(Cursor& c);
    bool advance(Cursor& c);
    bool next_solvable_arc(Cursor& c);
    void emit(const Cursor& c, SolutionTree& tree) const;

    SearchSpace* space_;
    NodeId root_;
    std::unique_ptr<Cursor> top_;
    bool finished_ = false;
};

}  // namespace aoplan
