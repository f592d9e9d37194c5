#include "aoplan/search/tree_enumerator.hpp"

#include <utility>

namespace aoplan {

struct TreeEnumerator::Cursor {
    NodeId node = 0;
    bool goal = false;      // at the trivial tree {node}
    bool expands = false;   // has trees through its hyperarcs too (not a goal)
    std::size_t arc = 0;  // current hyperarc index in the graph
    std::size_t end = 0;
    Cursor* first = nullptr;  // owned by cursors_; null at a goal
    Cursor* second = nullptr;
};

TreeEnumerator::TreeEnumerator(SearchSpace& space, NodeId root) : space_(&space), root_(root) {}
TreeEnumerator::~TreeEnumerator() = default;
// Moving the vector of cursors keeps their addresses, so top_ and the links stay valid; the
// enumerator moved from starts again from its first tree.
TreeEnumerator::TreeEnumerator(TreeEnumerator&& other) noexcept
    : space_(other.space_),
      root_(other.root_),
      top_(std::exchange(other.top_, nullptr)),
      cursors_(std::move(other.cursors_)),
      free_(std::move(other.free_)),
      finished_(std::exchange(other.finished_, false)) {
    other.cursors_.clear();
    other.free_.clear();
}
TreeEnumerator& TreeEnumerator::operator=(TreeEnumerator&& other) noexcept {
    if (this != &other) {
        space_ = other.space_;
        root_ = other.root_;
        top_ = std::exchange(other.top_, nullptr);
        cursors_ = std::move(other.cursors_);
        free_ = std::move(other.free_);
        finished_ = std::exchange(other.finished_, false);
        other.cursors_.clear();
        other.free_.clear();
    }
    return *this;
}

TreeEnumerator::Cursor* TreeEnumerator::make(NodeId node) {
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

void TreeEnumerator::release(Cursor* c) {
    if (!c) return;
    release(c->first);
    release(c->second);
    c->first = c->second = nullptr;
    free_.push_back(c);
}

// Moves c.arc forward to the first hyperarc (from c.arc on) whose halves are both solvable,
// and starts cursors on them.
bool TreeEnumerator::next_solvable_arc(Cursor& c) {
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
TreeEnumerator::Cursor* TreeEnumerator::restart(Cursor* c, NodeId node) {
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
void TreeEnumerator::start(Cursor& c) {
    c.expands = !space_->is_goal(c.node);
    c.goal = !c.expands || space_->may_stop(c.node);
    if (c.goal) return;
    start_arcs(c);
}

bool TreeEnumerator::start_arcs(Cursor& c) {
    const ArcRange arcs = space_->graph().hyperarcs(c.node);
    c.arc = arcs.begin;
    c.end = arcs.end;
    return next_solvable_arc(c);
}

bool TreeEnumerator::advance(Cursor& c) {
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

void TreeEnumerator::emit(const Cursor& c, SolutionTree& tree) const {
    const std::size_t k = tree.vertices.size();
    tree.vertices.push_back({c.node, SolutionTree::tip, -1, -1});
    if (c.goal) return;
    tree.vertices[k].arc = c.arc;
    tree.vertices[k].first = static_cast<int>(tree.vertices.size());
    emit(*c.first, tree);
    tree.vertices[k].second = static_cast<int>(tree.vertices.size());
    emit(*c.second, tree);
}

bool TreeEnumerator::next(SolutionTree& tree) {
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

std::optional<SolutionTree> TreeEnumerator::next() {
    SolutionTree tree;
    if (!next(tree)) return std::nullopt;
    return tree;
}

}  // namespace aoplan
