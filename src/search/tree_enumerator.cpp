#include "aoplan/search/tree_enumerator.hpp"

#include <algorithm>
#include <utility>

namespace aoplan {

TreeEnumerator::TreeEnumerator(SearchSpace& space, NodeId root) : space_(&space), root_(root) {}

TreeEnumerator::TreeEnumerator(TreeEnumerator&& other) noexcept
    : space_(other.space_),
      root_(other.root_),
      tree_(std::move(other.tree_)),
      frames_(std::move(other.frames_)),
      pending_(std::move(other.pending_)),
      started_(std::exchange(other.started_, false)),
      finished_(std::exchange(other.finished_, false)) {
    other.tree_.vertices.clear();
    other.frames_.clear();
    other.pending_.clear();
}

TreeEnumerator& TreeEnumerator::operator=(TreeEnumerator&& other) noexcept {
    if (this != &other) {
        space_ = other.space_;
        root_ = other.root_;
        tree_ = std::move(other.tree_);
        frames_ = std::move(other.frames_);
        pending_ = std::move(other.pending_);
        started_ = std::exchange(other.started_, false);
        finished_ = std::exchange(other.finished_, false);
        other.tree_.vertices.clear();
        other.frames_.clear();
        other.pending_.clear();
    }
    return *this;
}

// The first hyperarc in [from, end) whose halves are both solvable, or `end`.
std::size_t TreeEnumerator::first_solvable_arc(std::size_t from, std::size_t end) {
    const AndOrGraph& g = space_->graph();
    for (; from < end; ++from) {
        const Hyperarc h = g.hyperarc(from);  // a copy: solvable() may grow the graph
        if (space_->solvable(h.first) && space_->solvable(h.second)) break;
    }
    return from;
}

// Vertex k to its next tree through another hyperarc, if it has one.
bool TreeEnumerator::move_vertex(std::size_t k) {
    SolutionTree::Vertex& v = tree_.vertices[k];
    Frame& f = frames_[k];
    std::size_t from = v.arc + 1;
    if (v.arc == SolutionTree::tip) {
        if (!f.expands) return false;  // a goal
        // An optional goal goes on from its trivial tree to the trees through its hyperarcs.
        const ArcRange arcs = space_->graph().hyperarcs(v.node);
        f.end = arcs.end;
        from = arcs.begin;
    }
    const std::size_t arc = first_solvable_arc(from, f.end);
    if (arc == f.end) return false;
    v.arc = arc;
    return true;
}

// Places `next` and then what waits on pending_ (second halves), each on its first tree: from
// each vertex down its first halves, which preorder puts right after it, to a tip, leaving the
// second halves on pending_ on the way.
void TreeEnumerator::complete(Pending next) {
    SearchSpace& space = *space_;
    for (;;) {
        const auto k = static_cast<int>(tree_.vertices.size());
        tree_.vertices.push_back({next.node, SolutionTree::tip, -1, -1});
        if (next.parent >= 0) {
            SolutionTree::Vertex& parent = tree_.vertices[static_cast<std::size_t>(next.parent)];
            (next.second ? parent.second : parent.first) = k;
        }
        const bool expands = !space.is_goal(next.node);
        frames_.push_back({0, next.parent, expands});
        // A goal, or an optional goal, starts at its trivial tree.
        if (expands && !space.may_stop(next.node)) {
            const ArcRange arcs = space.graph().hyperarcs(next.node);
            // Never arcs.end: only solvable nodes are placed, and this one is no goal.
            const std::size_t arc = first_solvable_arc(arcs.begin, arcs.end);
            const Hyperarc h = space.graph().hyperarc(arc);
            tree_.vertices[static_cast<std::size_t>(k)].arc = arc;
            frames_[static_cast<std::size_t>(k)].end = arcs.end;
            pending_.push_back({h.second, k, true});
            next = {h.first, k, false};
            continue;
        }
        if (pending_.empty()) return;
        next = pending_.back();
        pending_.pop_back();
    }
}

bool TreeEnumerator::advance() {
    if (finished_) return false;
    if (!started_) {
        started_ = true;
        if (!space_->solvable(root_)) {
            finished_ = true;
            return false;
        }
        tree_.vertices.clear();
        frames_.clear();
        pending_.clear();
        complete({root_, -1, false});
        return true;
    }
    for (std::size_t k = tree_.vertices.size(); k-- > 0;) {
        if (tree_.vertices[k].arc == SolutionTree::tip && !frames_[k].expands) continue;  // a goal: most of them
        if (!move_vertex(k)) continue;
        // After k's subtree in preorder come the second halves of the ancestors whose first
        // half holds k, the nearest ancestor's first: they wait on pending_, under k's own.
        pending_.clear();
        for (std::size_t child = k; frames_[child].parent >= 0;) {
            const auto parent = static_cast<std::size_t>(frames_[child].parent);
            if (child == parent + 1)  // the first half (preorder puts it next to its parent)
                pending_.push_back({space_->graph().hyperarc(tree_.vertices[parent].arc).second, static_cast<int>(parent), true});
            child = parent;
        }
        std::reverse(pending_.begin(), pending_.end());
        const Hyperarc h = space_->graph().hyperarc(tree_.vertices[k].arc);
        pending_.push_back({h.second, static_cast<int>(k), true});
        tree_.vertices.resize(k + 1);
        frames_.resize(k + 1);
        complete({h.first, static_cast<int>(k), false});
        return true;
    }
    finished_ = true;
    return false;
}

bool TreeEnumerator::next(SolutionTree& tree) {
    if (!advance()) return false;
    tree.vertices.assign(tree_.vertices.begin(), tree_.vertices.end());
    return true;
}

std::optional<SolutionTree> TreeEnumerator::next() {
    if (!advance()) return std::nullopt;
    return tree_;
}

}  // namespace aoplan
