#include "aoplan/search/tree_counter.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <type_traits>
#include <utility>

#include "search/numbers.hpp"

namespace aoplan {
namespace {

using detail::GmpNumbers;
using detail::Overflow;
using detail::Wide;
using detail::WideNumbers;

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

// C(n, k), Pascal's triangle grown row by row as larger task counts appear: one addition per
// entry instead of a binomial per pair of task counts. With 128-bit numbers an entry that does
// not fit is 0 (no binomial is) and looking it up throws Overflow. Past max_rows (products
// whose trees have hundreds of tasks) the triangle would cost quadratic memory, so such
// entries are computed each time.
template <class Numbers>
class Binomials {
    using Number = typename Numbers::Number;
    static constexpr bool wide = std::is_same_v<Number, Wide>;
    static constexpr std::size_t max_rows = 256;

public:
    // The reference is valid until the next call.
    const Number& operator()(std::size_t n, std::size_t k) {
        if (n >= rows_) [[unlikely]] {
            if (n >= max_rows) return beyond_table(n, k);
            grow(n + 1);
        }
        const Number& c = table_[n * (n + 1) / 2 + k];
        if constexpr (wide)
            if (c == 0) throw Overflow{};
        return c;
    }

private:
    void grow(std::size_t rows) {
        table_.resize(rows * (rows + 1) / 2);
        for (std::size_t n = rows_; n < rows; ++n) {
            Number* row = &table_[n * (n + 1) / 2];
            const Number* above = row - n;  // row n - 1, n entries
            Numbers::one(row[0]);
            Numbers::one(row[n]);
            for (std::size_t k = 1; k < n; ++k) {
                if constexpr (wide) {
                    // 0 stays 0: a sum with a term that does not fit does not fit either.
                    const bool fits = above[k - 1] != 0 && above[k] != 0 && !__builtin_add_overflow(above[k - 1], above[k], &row[k]);
                    if (!fits) row[k] = 0;
                } else {
                    mpz_add(row[k].get_mpz_t(), above[k - 1].get_mpz_t(), above[k].get_mpz_t());
                }
            }
        }
        rows_ = rows;
    }
    const Number& beyond_table(std::size_t n, std::size_t k) {
        computed_ = Numbers::binomial(n, k);
        if constexpr (wide)
            if (computed_ == 0) throw Overflow{};  // or only its multiplicative formula does not fit: GMP will say
        return computed_;
    }

    std::vector<Number> table_;  // row n from n * (n + 1) / 2, entries k = 0..n
    std::size_t rows_ = 0;
    Number computed_{};
};

// Where the nodes' runs of orders live: blocks that never move, so a run stays where it was
// written and the store grows without copying (a vector would move every count at each
// doubling and touch twice the memory; page faults are a good part of a count's time).
template <class Number>
class Runs {
public:
    Runs() = default;
    Runs(Runs&& other) noexcept
        : block_size_(other.block_size_),
          blocks_(std::move(other.blocks_)),
          next_(std::exchange(other.next_, nullptr)),
          left_(std::exchange(other.left_, 0)) {}
    Runs& operator=(Runs&& other) noexcept {
        block_size_ = other.block_size_;
        blocks_ = std::move(other.blocks_);
        next_ = std::exchange(other.next_, nullptr);
        left_ = std::exchange(other.left_, 0);
        return *this;
    }

    // `count` zeros.
    Number* allocate(std::size_t count) {
        if (count > left_) {
            const std::size_t size = std::max(count, block_size_);
            blocks_.push_back(std::make_unique<Number[]>(size));
            next_ = blocks_.back().get();
            left_ = size;
            block_size_ = std::min(2 * block_size_, max_block_size);
        }
        Number* run = next_;
        next_ += count;
        left_ -= count;
        return run;
    }

private:
    // Small first: most graphs counted (a reassembly's) have a few dozen nodes.
    static constexpr std::size_t max_block_size = 4096;
    std::size_t block_size_ = 64;
    std::vector<std::unique_ptr<Number[]>> blocks_;
    Number* next_ = nullptr;
    std::size_t left_ = 0;
};

// The tallies of the nodes counted so far, in one kind of numbers: per node the trees and a run
// of orders by task count (no allocation per node, nor with 128-bit numbers per entry).
template <class Numbers>
class NodeTallies {
    using Number = typename Numbers::Number;
    static constexpr std::uint32_t not_counted = std::numeric_limits<std::uint32_t>::max();

public:
    NodeTallies() = default;
    NodeTallies(const NodeTallies& other) { copy(other); }
    NodeTallies(NodeTallies&&) noexcept = default;
    NodeTallies& operator=(NodeTallies&&) noexcept = default;
    // The 128-bit tallies in GMP, once one count does not fit: what was counted is kept.
    template <class Other>
    explicit NodeTallies(const NodeTallies<Other>& other) {
        copy(other);
    }

    TreeCounts totals(SearchSpace& space, NodeId n) {
        const Tally& t = tally(space, n);
        TreeCounts out{Numbers::to_count(t.trees), 0};
        try {
            Number sum{};
            for (std::size_t i = 0; i < t.order_count; ++i) Numbers::add(sum, t.orders[i]);
            out.sequences = Numbers::to_count(sum);
        } catch (const Overflow&) {
            // Every term fits but not their sum: the sum alone in GMP.
            for (std::size_t i = 0; i < t.order_count; ++i) out.sequences += Numbers::to_count(t.orders[i]);
        }
        return out;
    }

private:
    template <class>
    friend class NodeTallies;

    struct Tally {
        Number trees{};
        Number* orders = nullptr;               // orders[i]: the (tree, order) pairs of trees with
        std::uint32_t min_tasks = not_counted;  // min_tasks + i tasks,
        std::uint32_t order_count = 0;          // for i < order_count
        [[nodiscard]] bool counted() const { return min_tasks != not_counted; }
        [[nodiscard]] std::uint32_t max_tasks() const { return min_tasks + order_count - 1; }
        [[nodiscard]] bool is_goal() const { return order_count == 1 && min_tasks == 0; }  // only a goal has no task
    };

    template <class Other>
    void copy(const NodeTallies<Other>& other) {
        tallies_.resize(other.tallies_.size());
        for (std::size_t n = 0; n < tallies_.size(); ++n) {
            const auto& from = other.tallies_[n];
            if (!from.counted()) continue;  // also any node whose count overflowed halfway
            Tally& t = tallies_[n];
            t.trees = convert<Other>(from.trees);
            t.min_tasks = from.min_tasks;
            t.order_count = from.order_count;
            t.orders = runs_.allocate(t.order_count);
            for (std::size_t i = 0; i < t.order_count; ++i) t.orders[i] = convert<Other>(from.orders[i]);
        }
    }
    template <class Other>
    static Number convert(const typename Other::Number& x) {
        if constexpr (std::is_same_v<Other, Numbers>) return x;
        else return Other::to_count(x);  // 128 bits to GMP
    }

    const Tally& tally(SearchSpace& space, NodeId n) {
        if (n < tallies_.size() && tallies_[n].counted()) return tallies_[n];
        if (tallies_.size() <= n) tallies_.resize(n + 1);
        Tally t;
        if (space.is_goal(n)) {
            Numbers::one(t.trees);
            t.min_tasks = 0;
            t.order_count = 1;
            t.orders = runs_.allocate(1);
            Numbers::one(t.orders[0]);
            tallies_[n] = std::move(t);
            return tallies_[n];
        }
        // First the halves, which may grow tallies_, and the range of task counts of this
        // node's trees; then the sums, with no reference moved under them.
        const ArcRange arcs = space.graph().hyperarcs(n);
        // An optional goal also has its trivial tree: no task, one order.
        const bool stops = space.may_stop(n);
        std::uint32_t lo = stops ? 0 : std::numeric_limits<std::uint32_t>::max();
        std::uint32_t hi = 0;
        for (std::size_t k = arcs.begin; k < arcs.end; ++k) {
            const Hyperarc h = space.graph().hyperarc(k);
            if (Numbers::zero(tally(space, h.first).trees)) continue;  // the second half need not be built
            if (Numbers::zero(tally(space, h.second).trees)) continue;
            const Tally& a = tallies_[h.first];
            const Tally& b = tallies_[h.second];
            lo = std::min(lo, a.min_tasks + b.min_tasks + 1);
            hi = std::max(hi, a.max_tasks() + b.max_tasks() + 1);
        }
        if (lo > hi) {  // no tree
            t.min_tasks = 0;
            tallies_[n] = std::move(t);
            return tallies_[n];
        }
        // Left unowned if a count overflows (this node stays uncounted).
        Number* orders = runs_.allocate(hi - lo + 1);
        for (std::size_t k = arcs.begin; k < arcs.end; ++k) {
            const Hyperarc h = space.graph().hyperarc(k);
            const Tally& a = tallies_[h.first];
            if (Numbers::zero(a.trees)) continue;
            const Tally& b = tallies_[h.second];
            if (Numbers::zero(b.trees)) continue;
            Numbers::add_product(t.trees, a.trees, b.trees);
            // A half that is a goal adds no task and one order: the other half's orders as they
            // are, shifted by this task (the common case of a repair's disassembly).
            if (a.is_goal() || b.is_goal()) {
                const Tally& other = b.is_goal() ? a : b;
                for (std::size_t i = 0; i < other.order_count; ++i)
                    Numbers::add(orders[other.min_tasks + i + 1 - lo], other.orders[i]);
                continue;
            }
            for (std::size_t i = 0; i < a.order_count; ++i) {
                if (Numbers::zero(a.orders[i])) continue;
                const std::size_t ta = a.min_tasks + i;
                for (std::size_t j = 0; j < b.order_count; ++j) {
                    if (Numbers::zero(b.orders[j])) continue;
                    const std::size_t tb = b.min_tasks + j;
                    Numbers::add_product(orders[ta + tb + 1 - lo], a.orders[i], b.orders[j], binomials_(ta + tb, ta), scratch_);
                }
            }
        }
        if (stops) {
            Number one{};
            Numbers::one(one);
            Numbers::add(t.trees, one);
            Numbers::add(orders[0], one);
        }
        t.orders = orders;
        t.min_tasks = lo;
        t.order_count = hi - lo + 1;
        tallies_[n] = std::move(t);
        return tallies_[n];
    }

    std::vector<Tally> tallies_;  // by node id
    Runs<Number> runs_;
    Binomials<Numbers> binomials_;
    Number scratch_{};
};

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

struct TreeCounter::Tallies {
    NodeTallies<WideNumbers> wide;
    std::optional<NodeTallies<GmpNumbers>> gmp;  // from the first count that does not fit in 128 bits on
};

TreeCounter::TreeCounter(SearchSpace& space) : space_(space) {}
TreeCounter::~TreeCounter() = default;
TreeCounter::TreeCounter(const TreeCounter& other)
    : space_(other.space_), tallies_(other.tallies_ ? std::make_unique<Tallies>(*other.tallies_) : nullptr) {}
TreeCounter::TreeCounter(TreeCounter&& other) noexcept = default;

TreeCounts TreeCounter::count(NodeId n) {
    if (!tallies_) tallies_ = std::make_unique<Tallies>();
    Tallies& t = *tallies_;
    if (!t.gmp) {
        try {
            return t.wide.totals(space_, n);
        } catch (const Overflow&) {
            // The nodes counted before this one are exact: only the rest is counted in GMP.
            t.gmp.emplace(t.wide);
            t.wide = {};
        }
    }
    return t.gmp->totals(space_, n);
}

}  // namespace aoplan
