#pragma once
// An AND/OR graph seen through a goal set: which nodes are goals, and which nodes have at
// least one solution tree (SOLVE-ASSEMBLY returns a non-empty list). Both are memoised per
// node and shared by the searches (enumeration, counting, diagnosis) that run over it.

#include <cstdint>
#include <vector>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/graph/goal_set.hpp"

namespace aoplan {

class SearchSpace {
public:
    SearchSpace(AndOrGraph& graph, const GoalSet& goals) : graph_(graph), goals_(goals) {}

    [[nodiscard]] AndOrGraph& graph() { return graph_; }
    [[nodiscard]] const AndOrGraph& graph() const { return graph_; }

    // A tree must end at n (GoalSet::is_goal). Inline where known: the searches ask it of
    // every half of every hyperarc they look at.
    [[nodiscard]] bool is_goal(NodeId n) { return n < goal_.size() && goal_[n] != unknown ? goal_[n] == yes : find_goal(n); }
    // A tree may end at n or go on through it (GoalSet::may_stop of a node that is no goal).
    [[nodiscard]] bool may_stop(NodeId n) {
        return n < may_stop_.size() && may_stop_[n] != unknown ? may_stop_[n] == yes : find_may_stop(n);
    }
    // Has a solution tree. Goal nodes are never expanded. Inline where known, as is_goal.
    [[nodiscard]] bool solvable(NodeId n) {
        return n < solvable_.size() && solvable_[n] != unknown ? solvable_[n] == yes : find_solvable(n);
    }
    // The hyperarcs of a non-goal node (optional goals included) whose two halves are both
    // solvable.
    [[nodiscard]] std::vector<std::size_t> solvable_arcs(NodeId n);
    // The graph lost hyperarcs (AndOrGraph::narrow): which nodes are solvable is found again;
    // goals stay what they were.
    void graph_narrowed() { solvable_.clear(); }

private:
    enum : std::uint8_t { unknown = 0, no = 1, yes = 2 };
    std::uint8_t& slot(std::vector<std::uint8_t>& memo, NodeId n);
    bool find_goal(NodeId n);
    bool find_may_stop(NodeId n);
    bool find_solvable(NodeId n);

    AndOrGraph& graph_;
    const GoalSet& goals_;
    std::vector<std::uint8_t> goal_;
    std::vector<std::uint8_t> may_stop_;
    std::vector<std::uint8_t> solvable_;
};

}  // namespace aoplan
