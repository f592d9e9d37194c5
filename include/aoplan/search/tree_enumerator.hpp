#pragma once
// SOLVE-ASSEMBLY / SOLVE-TASK as a lazy enumeration: next() hands out one solution tree at a
// time, in a fixed order, holding only the current tree, so the millionth tree costs no memory
// for the 999,999 before it. The order: hyperarcs in graph order at each node, the second
// half's trees varying fastest. That order is an odometer over the tree's vertices in preorder
// (vertex, first half, second half), the last vertex fastest: the next tree moves the last
// vertex that has another solvable hyperarc (or, at an optional goal still at its trivial
// tree, its first one) and puts every vertex after it on its first tree. So only a suffix of
// the vertices changes from one tree to the next, and it is rewritten in place: once the first
// trees are out, going from one tree to the next allocates nothing.

#include <cstddef>
#include <optional>
#include <vector>

#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/solution_tree.hpp"

namespace aoplan {

class TreeEnumerator {
public:
    TreeEnumerator(SearchSpace& space, NodeId root);
    // The enumerator moved from starts again from its first tree.
    TreeEnumerator(TreeEnumerator&& other) noexcept;
    TreeEnumerator& operator=(TreeEnumerator&& other) noexcept;
    TreeEnumerator(const TreeEnumerator&) = delete;
    TreeEnumerator& operator=(const TreeEnumerator&) = delete;
    ~TreeEnumerator() = default;

    // The next solution tree, or nothing when all have been given.
    std::optional<SolutionTree> next();
    // The same, into `tree` (its vertices replaced, their storage kept): false when all have
    // been given.
    bool next(SolutionTree& tree);
    // The same without a copy: moves on to the next tree, which tree() then shows (valid until
    // the next call); false when all have been given.
    bool advance();
    [[nodiscard]] const SolutionTree& tree() const { return tree_; }

private:
    // What the odometer needs beyond each vertex of tree_ (same index).
    struct Frame {
        std::size_t end = 0;   // end of the vertex's hyperarc range, once it is on its hyperarcs
        int parent = -1;       // vertex index of the parent; -1 at the root
        bool expands = false;  // has trees through its hyperarcs (not a goal)
    };
    // A node still to be placed in preorder: its parent and which half of it it is.
    struct Pending {
        NodeId node;
        int parent;
        bool second;
    };
    bool move_vertex(std::size_t k);
    std::size_t first_solvable_arc(std::size_t from, std::size_t end);
    void complete(Pending next);

    SearchSpace* space_;
    NodeId root_;
    SolutionTree tree_;
    std::vector<Frame> frames_;
    std::vector<Pending> pending_;
    bool started_ = false;
    bool finished_ = false;
};

}  // namespace aoplan
