#include "aoplan/graph/search_space.hpp"

namespace aoplan {

std::uint8_t& SearchSpace::slot(std::vector<std::uint8_t>& memo, NodeId n) {
    if (memo.size() <= n) memo.resize(graph_.node_count() > n ? graph_.node_count() : n + 1, unknown);
    return memo[n];
}

bool SearchSpace::find_goal(NodeId n) {
    std::uint8_t& g = slot(goal_, n);
    if (g == unknown) g = goals_.is_goal(graph_.parts(n)) ? yes : no;
    return g == yes;
}

bool SearchSpace::find_may_stop(NodeId n) {
    std::uint8_t& m = slot(may_stop_, n);
    if (m == unknown) m = !is_goal(n) && goals_.may_stop(graph_.parts(n)) ? yes : no;
    return m == yes;
}

bool SearchSpace::find_solvable(NodeId n) {
    if (slot(solvable_, n) != unknown) return solvable_[n] == yes;
    bool found = is_goal(n) || may_stop(n);
    if (!found) {
        const ArcRange arcs = graph_.hyperarcs(n);
        for (std::size_t k = arcs.begin; k < arcs.end && !found; ++k) {
            const Hyperarc h = graph_.hyperarc(k);
            found = solvable(h.first) && solvable(h.second);
        }
    }
    slot(solvable_, n) = found ? yes : no;  // the vector may have grown during the recursion
    return found;
}

std::vector<std::size_t> SearchSpace::solvable_arcs(NodeId n) {
    std::vector<std::size_t> out;
    if (is_goal(n)) return out;
    const ArcRange arcs = graph_.hyperarcs(n);
    for (std::size_t k = arcs.begin; k < arcs.end; ++k) {
        const Hyperarc h = graph_.hyperarc(k);
        if (solvable(h.first) && solvable(h.second)) out.push_back(k);
    }
    return out;
}

}  // namespace aoplan
