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

// Puts vertex k on the first hyperarc from `from` on (up to its range's end) whose halves are
// both solvable, and its halves on pending_ (the first on top).
bool TreeEnumerator::first_solvable_arc(std::size_t k, std::size_t from) {
    const AndOrGraph& g = space_->graph();
    for (std::size_t a = from, end = frames_[k].end; a < end; ++a) {
        const Hyperarc h = g.hyperarc(a);  // a copy: solvable() may grow the graph
        if (!space_->solvable(h.first) || !space_->solvable(h.second)) continue;
        tree_.vertices[k].arc = a;
        pending_.push_back({h.second, static_cast<int>(k), true});
        pending_.push_back({h.first, static_cast<int>(k), false});
        return true;
    }
    return false;
}

bool TreeEnumerator::move_vertex(std::size_t k) {
    SolutionTree::Vertex& v = tree_.vertices[k];
    Frame& f = frames_[k];
    if (v.arc != SolutionTree::tip) return first_solvable_arc(k, v.arc + 1);
    if (!f.expands) return false;  // a goal
    // An optional goal goes on from its trivial tree to the trees through its hyperarcs.
    const ArcRange arcs = space_->graph().hyperarcs(v.node);
    f.end = arcs.end;
    return first_solvable_arc(k, arcs.begin);
}

void TreeEnumerator::complete() {
    while (!pending_.empty()) {
        const Pending p = pending_.back();
        pending_.pop_back();
        const std::size_t k = tree_.vertices.size();
        tree_.vertices.push_back({p.node, SolutionTree::tip, -1, -1});
        if (p.parent >= 0) {
            SolutionTree::Vertex& parent = tree_.vertices[static_cast<std::size_t>(p.parent)];
            (p.second ? parent.second : parent.first) = static_cast<int>(k);
        }
        frames_.push_back({0, p.parent, !space_->is_goal(p.node)});
        // A goal, or an optional goal, starts at its trivial tree.
        if (!frames_[k].expands || space_->may_stop(p.node)) continue;
        const ArcRange arcs = space_->graph().hyperarcs(p.node);
        frames_[k].end = arcs.end;
        // Never false: only solvable nodes are placed, and this one is no goal.
        first_solvable_arc(k, arcs.begin);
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
        pending_.assign(1, {root_, -1, false});
        complete();
        return true;
    }
    pending_.clear();
    for (std::size_t k = tree_.vertices.size(); k-- > 0;) {
        if (!move_vertex(k)) continue;
        // pending_ holds k's halves, the first on top. The vertices after k's subtree in
        // preorder are the second halves of the ancestors whose first half holds k: they go
        // below, the nearest ancestor's nearest the top.
        for (std::size_t child = k; frames_[child].parent >= 0;) {
            const auto parent = static_cast<std::size_t>(frames_[child].parent);
            if (child == parent + 1)  // the first half (preorder puts it next to its parent)
                pending_.push_back({space_->graph().hyperarc(tree_.vertices[parent].arc).second, static_cast<int>(parent), true});
            child = parent;
        }
        std::reverse(pending_.begin(), pending_.end());
        std::swap(pending_[pending_.size() - 2], pending_.back());
        tree_.vertices.resize(k + 1);
        frames_.resize(k + 1);
        complete();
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
