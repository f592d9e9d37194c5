#include "aoplan/tree_counter.hpp"

namespace aoplan {
namespace {

// Orders and task count of the subtree at vertex k.
std::pair<Count, std::size_t> orders_below(const SolutionTree& t, std::size_t k) {
    const SolutionTree::Vertex& v = t.vertices[k];
    if (v.arc == SolutionTree::tip) return {Count(1), 0};
    auto [a, ta] = orders_below(t, static_cast<std::size_t>(v.first));
    auto [b, tb] = orders_below(t, static_cast<std::size_t>(v.second));
    Count choose;
    mpz_bin_uiui(choose.get_mpz_t(), ta + tb, ta);
    return {choose * a * b, ta + tb + 1};
}

}  // namespace

Count linear_orders(const SolutionTree& tree) {
    return tree.vertices.empty() ? Count(1) : orders_below(tree, 0).first;
}

Count linear_orders(const std::vector<SolutionTree>& forest) {
    Count out = 1;
    std::size_t tasks = 0;
    for (const SolutionTree& t : forest) {
        auto [orders, n] = t.vertices.empty() ? std::pair<Count, std::size_t>{1, 0} : orders_below(t, 0);
        Count choose;
        mpz_bin_uiui(choose.get_mpz_t(), tasks + n, n);
        out *= choose * orders;
        tasks += n;
    }
    return out;
}

TreeCounts TreeCounter::count(NodeId n) {
    const Tally& t = tally(n);
    TreeCounts out{t.trees, 0};
    for (const Count& c : t.orders_by_tasks) out.sequences += c;
    return out;
}

const TreeCounter::Tally& TreeCounter::tally(NodeId n) {
    if (tallies_.size() <= n) tallies_.resize(n + 1);
    if (tallies_[n].done) return tallies_[n];
    Tally t;
    t.done = true;
    if (space_.is_goal(n)) {
        t.trees = 1;
        t.orders_by_tasks = {Count(1)};
    } else {
        const ArcRange arcs = space_.graph().hyperarcs(n);
        Count choose;
        for (std::size_t k = arcs.begin; k < arcs.end; ++k) {
            const Hyperarc h = space_.graph().hyperarc(k);
            const Tally& a = tally(h.first);
            if (a.trees == 0) continue;
            const Tally& b = tally(h.second);
            if (b.trees == 0) continue;
            t.trees += a.trees * b.trees;
            const std::size_t lo = a.min_tasks + b.min_tasks + 1;
            const std::size_t hi = lo + (a.orders_by_tasks.size() - 1) + (b.orders_by_tasks.size() - 1);
            if (t.orders_by_tasks.empty()) {
                t.min_tasks = lo;
                t.orders_by_tasks.assign(hi - lo + 1, 0);
            } else if (lo < t.min_tasks) {
                t.orders_by_tasks.insert(t.orders_by_tasks.begin(), t.min_tasks - lo, Count(0));
                t.min_tasks = lo;
            }
            if (t.orders_by_tasks.size() < hi - t.min_tasks + 1) t.orders_by_tasks.resize(hi - t.min_tasks + 1, 0);
            for (std::size_t i = 0; i < a.orders_by_tasks.size(); ++i) {
                if (a.orders_by_tasks[i] == 0) continue;
                const std::size_t ta = a.min_tasks + i;
                for (std::size_t j = 0; j < b.orders_by_tasks.size(); ++j) {
                    if (b.orders_by_tasks[j] == 0) continue;
                    const std::size_t tb = b.min_tasks + j;
                    mpz_bin_uiui(choose.get_mpz_t(), ta + tb, ta);
                    t.orders_by_tasks[ta + tb + 1 - t.min_tasks] += choose * a.orders_by_tasks[i] * b.orders_by_tasks[j];
                }
            }
        }
    }
    if (tallies_.size() <= n) tallies_.resize(n + 1);
    tallies_[n] = std::move(t);
    return tallies_[n];
}

}  // namespace aoplan
