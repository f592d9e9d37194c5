#pragma once
// Solution trees in order of cost, lazily: the k-th cheapest tree of a node without building
// the others (the lazy k-best algorithm of Huang and Chiang for hypergraphs, 2005). The first
// tree is the AO* / dynamic-programming optimum (Martelli and Montanari); each further one costs
// a few heap operations per node it touches.
//
// The cost of a tree through a hyperarc is weight + c1 + c2 (`sum`: task counts and times) or
// weight + max(c1, c2) (`max`: the critical path, halves worked on in parallel). Both are
// monotone in c1 and c2, which is what makes the lazy order exact. Ties are broken by hyperarc
// order in the graph, then by the ranks of the halves.

#include <cstdint>
#include <deque>
#include <functional>
#include <optional>
#include <queue>
#include <set>
#include <tuple>
#include <vector>

#include "aoplan/search_space.hpp"
#include "aoplan/solution_tree.hpp"

namespace aoplan {

enum class Combine { sum, max };

class TreeRanker {
public:
    // The weight of a task that splits a node into these two halves.
    using Weight = std::function<double(const PartSet& first, const PartSet& second)>;

    TreeRanker(SearchSpace& space, Weight weight, Combine combine)
        : space_(space), weight_(std::move(weight)), combine_(combine) {}

    // The cost of the k-th cheapest tree of node n (k from 0), if n has that many trees.
    [[nodiscard]] std::optional<double> cost(NodeId n, std::size_t k);
    // That tree (std::out_of_range when n has no k-th tree).
    [[nodiscard]] SolutionTree tree(NodeId n, std::size_t k);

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
        bool started = false;
        std::vector<Derivation> found;
        std::priority_queue<Derivation, std::vector<Derivation>, std::greater<>> candidates;
        std::set<std::tuple<std::size_t, std::uint32_t, std::uint32_t>> queued;
    };
    NodeRanks& ranks(NodeId n);
    double arc_weight(std::size_t arc);
    void push(NodeRanks& r, std::size_t arc, std::uint32_t first_rank, std::uint32_t second_rank);
    void build(NodeId n, std::size_t k, SolutionTree& out);

    SearchSpace& space_;
    Weight weight_;
    Combine combine_;
    std::deque<NodeRanks> ranks_;  // a deque: growing it keeps references valid
    std::vector<double> arc_weights_;
    std::vector<bool> arc_weight_known_;
};

}  // namespace aoplan
