#pragma once
// Solution trees in order of cost, lazily: the k-th cheapest tree of a node without building
// the others (the lazy k-best algorithm of Huang and Chiang for hypergraphs, 2005). The first
// tree is the AO* / dynamic-programming optimum (Martelli and Montanari), found by one scan
// of each node's hyperarcs; a node's queue of further candidates is only built when a second
// tree of it is asked for, and each further tree costs a few heap operations per node it
// touches.
//
// The cost of a tree through a hyperarc is weight + c1 + c2 (`sum`: task counts and times) or
// weight + max(c1, c2) (`max`: the critical path, halves worked on in parallel). Both are
// monotone in c1 and c2, which is what makes the lazy order exact. Ties are broken by hyperarc
// order in the graph, then by the ranks of the halves.
//
// Best-first (constructed with roots): only the trees of those roots are asked for, and only
// the nodes a tree could pass through while costing no more than a budget are expanded. A
// Dijkstra search from the roots (an A* search, with the caller's lower bound below each node)
// gives each node the cost of the cheapest path of tasks down to it plus that bound: a lower
// bound on every tree through it (weights are never negative, and under both combinations a
// tree costs at least the weights along any of its paths plus its subtree at the end). The
// bound need not be consistent: a node whose path gets cheaper is taken in again. With every
// node whose bound exceeds the budget left out, the trees of a root that cost no more than the
// budget are exactly those of the whole graph, in the same order; an answer above the budget
// raises the budget and ranks again. A repair's disassembly, whose
// goals end most paths early, then never pays for the far side of the graph.
//
// On a graph that earlier searches expanded (a repair in progress keeps its disassembly graph
// from one replan to the next), the bound below a node already expanded is what its hyperarcs
// give, where that is more than the caller's: the least over them of the weight and the halves'
// bounds (goals 0, nodes not expanded the caller's bound, expanded ones the same way), worked
// out when the search first needs it. That is still a lower bound (by induction over the node's
// size: its hyperarcs are all there), and exact below a node whose cheapest trees lie in the
// expanded part; the search then takes in little more than the nodes of the cheapest trees.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <queue>
#include <tuple>
#include <vector>

#include "aoplan/graph/search_space.hpp"
#include "aoplan/search/solution_tree.hpp"

namespace aoplan {

enum class Combine { sum, max };

class TreeRanker {
public:
    // The weight of a task that splits a node into these two halves (never negative).
    using Weight = std::function<double(const PartSet& first, const PartSet& second)>;

    // Trees of any node.
    TreeRanker(SearchSpace& space, Weight weight, Combine combine);
    // A lower bound on the cost of every tree of a non-goal node (never more than the cheapest),
    // given its id and its parts.
    using LowerBound = std::function<double(NodeId node, const PartSet& parts)>;

    // Trees of `roots` only, best-first. `weights`, when given, keeps the weights by hyperarc
    // index outside the ranker (NaN: not known yet), for rankers of the same weight one after
    // another on a graph kept between them; it must outlive the ranker.
    TreeRanker(SearchSpace& space, Weight weight, Combine combine, std::vector<NodeId> roots, LowerBound lower_bound,
               std::vector<double>* weights = nullptr);

    // Not copied: the weights may be its own, by address.
    TreeRanker(const TreeRanker&) = delete;
    TreeRanker& operator=(const TreeRanker&) = delete;

    // The cost of the k-th cheapest tree of node n (k from 0), if n has that many trees.
    // Best-first: std::invalid_argument unless n is one of the roots.
    [[nodiscard]] std::optional<double> cost(NodeId n, std::size_t k);
    // That tree (std::out_of_range when n has no k-th tree).
    [[nodiscard]] SolutionTree tree(NodeId n, std::size_t k);

    // Best-first: takes in every node whose bound is within `budget` (expanding it, its lower
    // bound worked out), as ranking the roots' trees up to that cost would. What the ranker
    // gives does not change (it is exact for any budget); the graph grows ahead of searches to
    // come on it (a repair in progress: the replans after events that raise the best cost).
    void take_in(double budget);

private:
    struct Derivation {
        double cost;
        std::size_t arc;
        std::uint32_t first_rank, second_rank;
        bool operator>(const Derivation& o) const {
            return std::tie(cost, arc, first_rank, second_rank) > std::tie(o.cost, o.arc, o.first_rank, o.second_rank);
        }
    };
    struct NodeRanks {
        bool solved = false;      // found holds the best tree, if there is one
        bool queue_built = false;  // candidates hold the rest of the frontier
        std::vector<Derivation> found;
        std::priority_queue<Derivation, std::vector<Derivation>, std::greater<>> candidates;
    };
    // A node of the best-first search.
    struct Bound {
        double path;  // the cheapest path of tasks from a root found so far
        double rest;  // the lower bound below the node (NaN until needed)
        bool settled;
    };

    std::optional<double> ranked(NodeId n, std::size_t k);  // on the graph as pruned now
    NodeRanks& ranks(NodeId n) { return n < ranks_.size() ? ranks_[n] : grown_ranks(n); }
    NodeRanks& grown_ranks(NodeId n);
    void solve(NodeId n, NodeRanks& r);
    void build_queue(NodeId n, NodeRanks& r);
    bool usable(std::size_t arc);
    std::optional<Derivation> derive(std::size_t arc, std::uint32_t first_rank, std::uint32_t second_rank);
    void push(NodeRanks& r, std::size_t arc, std::uint32_t first_rank, std::uint32_t second_rank);
    double arc_weight(std::size_t arc);
    void build(NodeId n, std::size_t k, SolutionTree& out);
    // Best-first: settle() takes in every node whose bound is within the budget;
    // raise_budget() raises it past the cheapest node left out, and at most to `above` (an
    // answer found above the budget) where that is further; false when none is left out.
    void settle();
    bool raise_budget(std::optional<double> above);
    Bound& bound(NodeId n) { return n < bounds_.size() ? bounds_[n] : grown_bound(n); }
    Bound& grown_bound(NodeId n);
    // 0 at a goal; elsewhere lower_bound_, or at a node already expanded what its hyperarcs
    // give where that is more.
    double rest(NodeId n);

    SearchSpace& space_;
    Weight weight_;
    Combine combine_;
    std::deque<NodeRanks> ranks_;  // a deque: growing it keeps references valid
    std::vector<double> own_weights_;
    std::vector<double>* arc_weights_ = &own_weights_;  // NaN until first asked for

    // Best-first only.
    bool best_first_ = false;
    std::vector<NodeId> roots_;
    LowerBound lower_bound_;
    double budget_ = 0;
    bool whole_graph_ = false;  // nothing is pruned any more
    std::vector<Bound> bounds_;
    std::priority_queue<std::pair<double, NodeId>, std::vector<std::pair<double, NodeId>>, std::greater<>> open_;
};

}  // namespace aoplan
