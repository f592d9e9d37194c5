#pragma once
// The tree enumerator as it was before the odometer of src/search/tree_enumerator.cpp: a cursor
// per vertex of the current tree, linked to the cursors of its halves, advanced recursively
// (the second half first, then the first, then the vertex's own hyperarc) and written out as a
// tree afresh for each tree. Kept as the reference that the odometer is held against: the same
// trees in the same order.

#include <memory>
#include <optional>
#include <vector>

#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/solution_tree.hpp"

namespace aoplan::testing {

class CursorTreeEnumerator {
public:
    CursorTreeEnumerator(SearchSpace& space, NodeId root);
    ~CursorTreeEnumerator();
    CursorTreeEnumerator(const CursorTreeEnumerator&) = delete;
    CursorTreeEnumerator& operator=(const CursorTreeEnumerator&) = delete;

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

struct CursorTreeEnumerator::Cursor {
    NodeId node = 0;
    bool goal = false;      // at the trivial tree {node}
    bool expands = false;   // has trees through its hyperarcs too (not a goal)
    std::size_t arc = 0;  // current hyperarc index in the graph
    std::size_t end = 0;
    Cursor* first = nullptr;  // owned by cursors_; null at a goal
    Cursor* second = nullptr;
};

inline CursorTreeEnumerator::CursorTreeEnumerator(SearchSpace& space, NodeId root) : space_(&space), root_(root) {}
inline CursorTreeEnumerator::~CursorTreeEnumerator() = default;
inline CursorTreeEnumerator::Cursor* CursorTreeEnumerator::make(NodeId node) {
    Cursor* c;
    if (free_.empty()) {
        cursors_.push_back(std::make_unique<Cursor>());
        c = cursors_.back().get();
    } else {
        c = free_.back();
        free_.pop_back();
    }
    *c = Cursor{};
    c->node = node;
    start(*c);
    return c;
}

inline void CursorTreeEnumerator::release(Cursor* c) {
    if (!c) return;
    release(c->first);
    release(c->second);
    c->first = c->second = nullptr;
    free_.push_back(c);
}

// Moves c.arc forward to the first hyperarc (from c.arc on) whose halves are both solvable,
// and starts cursors on them.
inline bool CursorTreeEnumerator::next_solvable_arc(Cursor& c) {
    AndOrGraph& g = space_->graph();
    for (; c.arc < c.end; ++c.arc) {
        const Hyperarc h = g.hyperarc(c.arc);
        if (!space_->solvable(h.first) || !space_->solvable(h.second)) continue;
        c.first = restart(c.first, h.first);
        c.second = restart(c.second, h.second);
        return true;
    }
    release(c.first);
    release(c.second);
    c.first = c.second = nullptr;
    return false;
}

// Puts `c` (a cursor no longer needed where it is, or null) on the first tree of `node`,
// reusing the cursors below it.
inline CursorTreeEnumerator::Cursor* CursorTreeEnumerator::restart(Cursor* c, NodeId node) {
    if (!c) return make(node);
    c->node = node;
    c->arc = c->end = 0;
    start(*c);
    if (c->goal) {
        release(c->first);
        release(c->second);
        c->first = c->second = nullptr;
    }
    return c;
}

// Puts a cursor on the first tree of its (solvable) node: the trivial tree of a goal or an
// optional goal, else the first through a hyperarc.
inline void CursorTreeEnumerator::start(Cursor& c) {
    c.expands = !space_->is_goal(c.node);
    c.goal = !c.expands || space_->may_stop(c.node);
    if (c.goal) return;
    start_arcs(c);
}

inline bool CursorTreeEnumerator::start_arcs(Cursor& c) {
    const ArcRange arcs = space_->graph().hyperarcs(c.node);
    c.arc = arcs.begin;
    c.end = arcs.end;
    return next_solvable_arc(c);
}

inline bool CursorTreeEnumerator::advance(Cursor& c) {
    if (c.goal) {
        // An optional goal goes on from its trivial tree to the trees through its hyperarcs.
        if (!c.expands) return false;
        c.goal = false;
        return start_arcs(c);
    }
    if (advance(*c.second)) return true;
    if (advance(*c.first)) {
        c.second = restart(c.second, space_->graph().hyperarc(c.arc).second);
        return true;
    }
    ++c.arc;
    return next_solvable_arc(c);
}

inline void CursorTreeEnumerator::emit(const Cursor& c, SolutionTree& tree) const {
    const std::size_t k = tree.vertices.size();
    tree.vertices.push_back({c.node, SolutionTree::tip, -1, -1});
    if (c.goal) return;
    tree.vertices[k].arc = c.arc;
    tree.vertices[k].first = static_cast<int>(tree.vertices.size());
    emit(*c.first, tree);
    tree.vertices[k].second = static_cast<int>(tree.vertices.size());
    emit(*c.second, tree);
}

inline bool CursorTreeEnumerator::next(SolutionTree& tree) {
    if (finished_) return false;
    if (!top_) {
        if (!space_->solvable(root_)) {
            finished_ = true;
            return false;
        }
        top_ = make(root_);
    } else if (!advance(*top_)) {
        finished_ = true;
        release(top_);
        top_ = nullptr;
        return false;
    }
    tree.vertices.clear();
    emit(*top_, tree);
    return true;
}

inline std::optional<SolutionTree> CursorTreeEnumerator::next() {
    SolutionTree tree;
    if (!next(tree)) return std::nullopt;
    return tree;
}

}  // namespace aoplan::testing
