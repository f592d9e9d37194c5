#include "aoplan/search/tree_enumerator.hpp"

namespace aoplan {

struct TreeEnumerator::Cursor {
    NodeId node = 0;
    bool goal = false;      // at the trivial tree {node}
    bool expands = false;   // has trees through its hyperarcs too (not a goal)
    std::size_t arc = 0;  // current hyperarc index in the graph
    std::size_t end = 0;
    std::unique_ptr<Cursor> first;
    std::unique_ptr<Cursor> second;
};

TreeEnumerator::TreeEnumerator(SearchSpace& space, NodeId root) : space_(&space), root_(root) {}
TreeEnumerator::~TreeEnumerator() = default;
TreeEnumerator::TreeEnumerator(TreeEnumerator&&) noexcept = default;
TreeEnumerator& TreeEnumerator::operator=(TreeEnumerator&&) noexcept = default;

// Moves c.arc forward to the first hyperarc (from c.arc on) whose halves are both solvable,
// and starts cursors on them.
bool TreeEnumerator::next_solvable_arc(Cursor& c) {
    AndOrGraph& g = space_->graph();
    for (; c.arc < c.end; ++c.arc) {
        const Hyperarc h = g.hyperarc(c.arc);
        if (!space_->solvable(h.first) || !space_->solvable(h.second)) continue;
        c.first = std::make_unique<Cursor>();
        c.first->node = h.first;
        start(*c.first);
        c.second = std::make_unique<Cursor>();
        c.second->node = h.second;
        start(*c.second);
        return true;
    }
    return false;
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
        c.second = std::make_unique<Cursor>();
        c.second->node = space_->graph().hyperarc(c.arc).second;
        start(*c.second);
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

std::optional<SolutionTree> TreeEnumerator::next() {
    if (finished_) return std::nullopt;
    if (!top_) {
        if (!space_->solvable(root_)) {
            finished_ = true;
            return std::nullopt;
        }
        top_ = std::make_unique<Cursor>();
        top_->node = root_;
        start(*top_);
    } else if (!advance(*top_)) {
        finished_ = true;
        top_.reset();
        return std::nullopt;
    }
    SolutionTree tree;
    emit(*top_, tree);
    return tree;
}

}  // namespace aoplan
