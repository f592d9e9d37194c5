#include "aoplan/search/tree_ranker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace aoplan {

namespace {
constexpr double unreached = std::numeric_limits<double>::infinity();
constexpr double unknown = std::numeric_limits<double>::quiet_NaN();
// The derivation of an optional goal's trivial tree: no hyperarc, no cost.
constexpr std::size_t stop_here = static_cast<std::size_t>(-1);
}  // namespace

TreeRanker::TreeRanker(SearchSpace& space, Weight weight, Combine combine)
    : space_(space), weight_(std::move(weight)), combine_(combine) {}

TreeRanker::TreeRanker(SearchSpace& space, Weight weight, Combine combine, std::vector<NodeId> roots, LowerBound lower_bound,
                       std::vector<double>* weights)
    : space_(space), weight_(std::move(weight)), combine_(combine), best_first_(true), roots_(std::move(roots)),
      lower_bound_(std::move(lower_bound)) {
    if (weights) arc_weights_ = weights;
    for (NodeId r : roots_) {
        bound(r).path = 0;
        open_.emplace(rest(r), r);
    }
    if (!open_.empty()) budget_ = open_.top().first;
    settle();
}

TreeRanker::Bound& TreeRanker::grown_bound(NodeId n) {
    bounds_.resize(std::max<std::size_t>(space_.graph().node_count(), n + 1), Bound{unreached, unknown, false});
    return bounds_[n];
}

double TreeRanker::rest(NodeId n) {
    if (const double r = bound(n).rest; !std::isnan(r)) return r;
    double r = 0.0;
    if (!space_.is_goal(n) && !space_.may_stop(n)) {
        r = std::max(0.0, lower_bound_(n, space_.graph().parts(n)));
        AndOrGraph& g = space_.graph();
        if (g.expanded(n)) {
            // Expanded by an earlier search: the least its hyperarcs give, the halves' bounds
            // worked out the same way first (they are smaller, so this ends).
            const ArcRange arcs = g.hyperarcs(n);
            double least = unreached;
            for (std::size_t a = arcs.begin; a < arcs.end; ++a) {
                const double w = arc_weight(a);
                if (w < 0) {
                    least = unreached;  // outside the contract: settle() gives up pruning
                    break;
                }
                const Hyperarc h = g.hyperarc(a);
                const double first = space_.is_goal(h.first) ? 0.0 : rest(h.first);
                const double second = space_.is_goal(h.second) ? 0.0 : rest(h.second);
                least = std::min(least, combine_ == Combine::sum ? w + first + second : w + std::max(first, second));
            }
            // No hyperarc: no tree, which the search finds; the bound stays finite.
            if (least != unreached) r = std::max(r, least);
        }
    }
    bound(n).rest = r;  // after the halves': their bounds may have grown the table
    return r;
}

void TreeRanker::settle() {
    while (!whole_graph_ && !open_.empty() && open_.top().first <= budget_) {
        const auto [key, n] = open_.top();
        open_.pop();
        const double below = rest(n);
        Bound& b = bound(n);
        if (b.settled || key > b.path + below) continue;  // stale entry
        b.settled = true;
        if (space_.is_goal(n)) continue;
        const double path = b.path;
        const ArcRange arcs = space_.graph().hyperarcs(n);
        for (std::size_t a = arcs.begin; a < arcs.end; ++a) {
            const double w = arc_weight(a);
            if (w < 0) {
                // Outside the contract: without the lower bounds nothing may be pruned.
                whole_graph_ = true;
                ranks_.clear();
                return;
            }
            const Hyperarc h = space_.graph().hyperarc(a);
            for (NodeId c : {h.first, h.second}) {
                if (space_.is_goal(c)) continue;
                const double below_c = rest(c);
                Bound& bc = bound(c);
                if (path + w < bc.path) {
                    // Taken in again if it already was: with a bound that is not consistent (a
                    // task that leaves faulty parts on both sides) a cheaper path can come
                    // later, and the nodes below must see it.
                    bc.path = path + w;
                    bc.settled = false;
                    open_.emplace(path + w + below_c, c);
                }
            }
        }
    }
}

bool TreeRanker::raise_budget(std::optional<double> above) {
    while (!open_.empty() && bound(open_.top().second).settled) open_.pop();
    if (open_.empty()) {
        whole_graph_ = true;  // everything reachable is settled: the ranks stand as they are
        return false;
    }
    // Geometric steps keep the re-ranking to a constant factor of the last round; an answer
    // found above the budget caps the step, since the true answer is no dearer.
    double next = budget_ + 0.25 * budget_;
    if (above) next = std::min(next, *above);
    budget_ = std::max(next, open_.top().first);
    ranks_.clear();
    settle();
    return true;
}

void TreeRanker::take_in(double budget) {
    if (!best_first_ || whole_graph_ || !(budget > budget_)) return;
    budget_ = budget;
    ranks_.clear();  // ranked on fewer nodes: found again on the nodes taken in
    settle();
}

bool TreeRanker::usable(std::size_t arc) {
    if (!best_first_ || whole_graph_) return true;
    const Hyperarc h = space_.graph().hyperarc(arc);
    for (NodeId c : {h.first, h.second})
        if (!space_.is_goal(c) && !bound(c).settled) return false;
    return true;
}

TreeRanker::NodeRanks& TreeRanker::grown_ranks(NodeId n) {
    ranks_.resize(n + 1);
    return ranks_[n];
}

double TreeRanker::arc_weight(std::size_t arc) {
    std::vector<double>& weights = *arc_weights_;
    if (weights.size() <= arc) weights.resize(std::max(space_.graph().hyperarc_count(), arc + 1), unknown);
    double& w = weights[arc];
    if (std::isnan(w)) {
        const Hyperarc& h = space_.graph().hyperarc(arc);
        w = weight_(space_.graph().parts(h.first), space_.graph().parts(h.second));
    }
    return w;
}

// The derivation (arc, ranks), if both halves have trees of those ranks.
std::optional<TreeRanker::Derivation> TreeRanker::derive(std::size_t arc, std::uint32_t first_rank, std::uint32_t second_rank) {
    const Hyperarc h = space_.graph().hyperarc(arc);
    const auto a = ranked(h.first, first_rank);
    if (!a) return std::nullopt;
    const auto b = ranked(h.second, second_rank);
    if (!b) return std::nullopt;
    const double w = arc_weight(arc);
    const double c = combine_ == Combine::sum ? w + *a + *b : w + std::max(*a, *b);
    return Derivation{c, arc, first_rank, second_rank};
}

void TreeRanker::push(NodeRanks& r, std::size_t arc, std::uint32_t first_rank, std::uint32_t second_rank) {
    if (auto d = derive(arc, first_rank, second_rank)) r.candidates.push(*d);
}

// The best tree: the least (cost, arc) over the hyperarcs with both halves at rank 0, the
// first the lazy queue would give.
void TreeRanker::solve(NodeId n, NodeRanks& r) {
    r.solved = true;
    const ArcRange arcs = space_.graph().hyperarcs(n);
    std::optional<Derivation> best;
    for (std::size_t a = arcs.begin; a < arcs.end; ++a) {
        if (!usable(a)) continue;
        const auto d = derive(a, 0, 0);
        if (d && (!best || d->cost < best->cost)) best = d;
    }
    // Last in the order of ties, as in the queue (stop_here is the largest arc index).
    if (space_.may_stop(n) && (!best || best->cost > 0)) best = Derivation{0.0, stop_here, 0, 0};
    if (best) r.found.push_back(*best);
}

// The rest of the frontier after the best tree: every other hyperarc at ranks (0, 0) and the
// best one's successors. Successors follow a tree over the rank pairs, (i, j) -> (i, j + 1)
// and (i, 0) -> (i + 1, 0), so each pair is queued once, after a pair that costs no more.
void TreeRanker::build_queue(NodeId n, NodeRanks& r) {
    r.queue_built = true;
    const Derivation best = r.found.front();
    const ArcRange arcs = space_.graph().hyperarcs(n);
    for (std::size_t a = arcs.begin; a < arcs.end; ++a)
        if (a != best.arc && usable(a)) push(r, a, 0, 0);
    if (best.arc == stop_here) return;
    if (space_.may_stop(n)) r.candidates.push(Derivation{0.0, stop_here, 0, 0});
    push(r, best.arc, 0, 1);
    push(r, best.arc, 1, 0);
}

std::optional<double> TreeRanker::ranked(NodeId n, std::size_t k) {
    if (space_.is_goal(n)) return k == 0 ? std::optional<double>(0.0) : std::nullopt;
    NodeRanks& r = ranks(n);
    if (!r.solved) solve(n, r);
    if (r.found.empty()) return std::nullopt;
    if (k > 0 && !r.queue_built) build_queue(n, r);
    while (r.found.size() <= k && !r.candidates.empty()) {
        const Derivation d = r.candidates.top();
        r.candidates.pop();
        r.found.push_back(d);
        if (d.arc == stop_here) continue;
        push(r, d.arc, d.first_rank, d.second_rank + 1);
        if (d.second_rank == 0) push(r, d.arc, d.first_rank + 1, 0);
    }
    if (r.found.size() <= k) return std::nullopt;
    return r.found[k].cost;
}

std::optional<double> TreeRanker::cost(NodeId n, std::size_t k) {
    if (!best_first_) return ranked(n, k);
    if (std::find(roots_.begin(), roots_.end(), n) == roots_.end())
        throw std::invalid_argument("TreeRanker: a best-first ranker ranks only the trees of its roots");
    for (;;) {
        const auto c = ranked(n, k);
        if (whole_graph_ || (c && *c <= budget_)) return c;
        raise_budget(c);
    }
}

void TreeRanker::build(NodeId n, std::size_t k, SolutionTree& out) {
    const std::size_t v = out.vertices.size();
    out.vertices.push_back({n, SolutionTree::tip, -1, -1});
    if (space_.is_goal(n)) return;
    const Derivation d = ranks(n).found[k];
    if (d.arc == stop_here) return;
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
