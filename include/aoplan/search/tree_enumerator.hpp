#pragma once
// SOLVE-ASSEMBLY / SOLVE-TASK as a lazy enumeration: next() hands out one solution tree at a
// time, in a fixed order, holding only the cursors of the current tree (one per vertex), so
// the millionth tree costs no memory for the 999,999 before it. The order: hyperarcs in graph
// order at each node, the second half's trees varying fastest. Cursors are kept and reused, so
// that once the first trees are out, going from one tree to the next allocates nothing (and
// nothing at all with next(SolutionTree&), which reuses the caller's tree).

#include <memory>
#include <optional>
#include <vector>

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
    // The same, into `tree` (its vertices replaced, their storage kept): false when all have
    // been given.
    bool next(SolutionTree& tree);

private:
    struct Cursor;
    void start(Cursor& c);
    bool start_arcs(Cursor& c);
    bool advance(Cursor& c);
    bool next_solvable_arc(Cursor& c);
    void emit(const Cursor& c, SolutionTree& tree) const;
    Cursor* make(NodeId node);  // a cursor on the first tree of `node`, from the free list if any
    void release(Cursor* c);    // back to the free list, with the cursors below it
    Cursor* restart(Cursor* c, NodeId node);

    SearchSpace* space_;
    NodeId root_;
    Cursor* top_ = nullptr;
    std::vector<std::unique_ptr<Cursor>> cursors_;  // every cursor made (addresses stay put)
    std::vector<Cursor*> free_;
    bool finished_ = false;
};

}  // namespace aoplan
