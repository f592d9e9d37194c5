#include "aoplan/tree_ranker.hpp"

#include <algorithm>
#include <stdexcept>

namespace aoplan {

TreeRanker::NodeRanks& TreeRanker::ranks(NodeId n) {
    if (ranks_.size() <= n) ranks_.resize(n + 1);
    return ranks_[n];
}

double TreeRanker::arc_weight(std::size_t arc) {
    if (arc_weights_.size() <= arc) {
        arc_weights_.resize(arc + 1, 0);
        arc_weight_known_.resize(arc + 1, false);
    }
    if (!arc_weight_known_[arc]) {
        const Hyperarc& h = space_.graph().hyperarc(arc);
        arc_weights_[arc] = weight_(space_.graph().parts(h.first), space_.graph().parts(h.second));
        arc_weight_known_[arc] = true;
    }
    return arc_weights_[arc];
}

// Queues the derivation (arc, ranks) if both halves have trees of those ranks.
void TreeRanker::push(NodeRanks& r, std::size_t arc, std::uint32_t first_rank, std::uint32_t second_rank) {
    if (!r.queued.emplace(arc, first_rank, second_rank).second) return;
    const Hyperarc h = space_.graph().hyperarc(arc);
    const auto a = cost(h.first, first_rank);
    if (!a) return;
    const auto b = cost(h.second, second_rank);
    if (!b) return;
    const double w = arc_weight(arc);
    const double c = combine_ == Combine::sum ? w + *a + *b : w + std::max(*a, *b);
    r.candidates.push({c, arc, first_rank, second_rank});
}

std::optional<double> TreeRanker::cost(NodeId n, std::size_t k) {
    if (space_.is_goal(n)) return k == 0 ? std::optional<double>(0.0) : std::nullopt;
    NodeRanks& r = ranks(n);
    if (!r.started) {
        r.started = true;
        const ArcRange arcs = space_.graph().hyperarcs(n);
        for (std::size_t a = arcs.begin; a < arcs.end; ++a) push(r, a, 0, 0);
    }
    while (r.found.size() <= k && !r.candidates.empty()) {
        const Derivation d = r.candidates.top();
        r.candidates.pop();
        r.found.push_back(d);
        push(r, d.arc, d.first_rank + 1, d.second_rank);
        push(r, d.arc, d.first_rank, d.second_rank + 1);
    }
    if (r.found.size() <= k) return std::nullopt;
    return r.found[k].cost;
}

void TreeRanker::build(NodeId n, std::size_t k, SolutionTree& out) {
    const std::size_t v = out.vertices.size();
    out.vertices.push_back({n, SolutionTree::tip, -1, -1});
    if (space_.is_goal(n)) return;
    const Derivation d = ranks(n).found[k];
    const Hyperarc h = space_.graph().hyperarc(d.arc);
    out.vertices[v].arc = d.arc;
    out.vertices[v].first = static_cast<int>(out.vertices.size());
    build(h.first, d.first_rank, out);
    out.vertices[v].second = static_cast<int>(out.vertices.size());
    build(h.second, d.second_rank, out);
}

SolutionTree TreeRanker::tree(NodeId n, std::size_t k) {
    if (!cost(n, k)) throw std::out_of_range("TreeRanker::tree: the node has fewer trees");
    SolutionTree t;
    build(n, k, t);
    return t;
}

}  // namespace aoplan
