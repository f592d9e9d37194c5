#include "search/dense_counter.hpp"

#include <algorithm>
#include <array>
#include <atomic>
#include <barrier>
#include <bit>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <new>
#include <span>
#include <string>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "search/counting.hpp"
#include "search/huge_pages.hpp"
#include "search/thread_team.hpp"

// A node's children are subsets of it, so sizes are a topological order of the graph, and the
// nodes of one size do not depend on each other: a level of work for the threads, with a
// barrier between levels. Every subset has a slot in an index (4 bytes: 0, or its node's
// number and a flag), and the nodes' counts lie in arrays by number, so that they take the
// room of the nodes only. Two sweeps:
//   Reach, from the whole product down. Each node of a level finds its tasks once (the split
//   generator and the task test, as the depth-first passes do), numbers their halves and keeps
//   the tasks for the second sweep: nothing when every split of the node is a task (its parts
//   all touch each other and every split passes: its tasks are then the sub-mask loop's, and
//   every subset of it is a node), else the numbers of the halves of each, in blocks up to a
//   cap (a node whose tasks found no room finds them again in the second sweep).
//   Tally, from the single parts up. Each node sums, over its tasks, the products of its
//   children's counts in 128 bits, unchecked (no count of a product this size can overflow:
//   complete_counts_fit below), with 64-bit factors while the counts of the smaller levels fit
//   64 bits. A node without a tree keeps the distance to the nearest dead end.
// The diagnosis (GraphCounts::dead_ends) must choose among equally near children as the
// depth-first pass does, by the generator's order of the tasks: it finds the tasks of the
// root and of the nodes along the way again with the generator (the distances do not depend
// on any order).

namespace aoplan::detail {
namespace {

// An index slot: 0 (not a node), busy (being numbered), or the node's number + 1 with the flag
// all_below when every non-empty proper subset of the set is a node too.
constexpr std::uint32_t all_below = std::uint32_t{1} << 31;
constexpr std::uint32_t busy = all_below - 1;
constexpr std::uint32_t number_bits = all_below - 1;

enum class Kept : std::uint8_t {
    none,         // found again by the generator
    every_split,  // its tasks are all its splits: the sub-mask loop
    stored,       // the numbers of the halves of each task
};

// A stored task: the halves' numbers, the first with its size in the top bits.
struct StoredTask {
    std::uint32_t first;  // size << 24 | number
    std::uint32_t second;
};
constexpr unsigned size_shift = 24;  // numbers are below 2^20

// A node of more than one part (trivial, for large_array; zero is Kept::none).
struct Node {
    Word set;
    std::uint32_t number;
    std::uint32_t tasks;
    const StoredTask* stored;  // Kept::stored
    Kept kept;
};

constexpr std::size_t poll_mask = 0x3FFF;  // limits are checked every 16,384 splits or so

// Full plans of a product of n parts never have more trees or sequences than those of the
// complete product of n parts (every split of every node a task): the tasks of any other
// node are some of those splits, and by induction on size its children have at most as many.
// There a node's counts depend on its size only; where they fit 128 bits, so does every term
// and partial sum of a count of any product as large (each is at most the count).
constexpr bool complete_counts_fit(std::size_t parts) {
    std::array<std::array<Wide, max_dense_parts + 1>, max_dense_parts + 1> binomial{};
    for (std::size_t k = 0; k <= parts; ++k)
        for (std::size_t j = 0; j <= k; ++j) binomial[k][j] = j == 0 || j == k ? 1 : binomial[k - 1][j - 1] + binomial[k - 1][j];
    std::array<Wide, max_dense_parts + 1> trees{}, sequences{};
    trees[1] = sequences[1] = 1;
    for (std::size_t k = 2; k <= parts; ++k)
        for (std::size_t j = 1; j < k; ++j) {  // the C(k - 1, j - 1) splits whose half with the lowest part has j parts
            Wide t = 0, q = 0;
            if (__builtin_mul_overflow(trees[j], trees[k - j], &t) || __builtin_mul_overflow(t, binomial[k - 1][j - 1], &t) ||
                __builtin_add_overflow(trees[k], t, &trees[k]) || __builtin_mul_overflow(sequences[j], sequences[k - j], &q) ||
                __builtin_mul_overflow(q, binomial[k - 2][j - 1], &q) || __builtin_mul_overflow(q, binomial[k - 1][j - 1], &q) ||
                __builtin_add_overflow(sequences[k], q, &sequences[k]))
                return false;
        }
    return true;
}
static_assert(complete_counts_fit(max_dense_parts), "128-bit counts suffice for the dense pass");

// The index, zero: from calloc, whose fresh pages are zero without being written, so that a
// sparse product touches few of them (a page, not a huge page, each).
template <class T>
LargeArray<T> zeroed_array(std::size_t count) {
    static_assert(std::is_trivial_v<T>);
    void* p = std::calloc(count, sizeof(T));
    if (!p) throw std::bad_alloc();
    return LargeArray<T>(static_cast<T*>(p));
}

unsigned bit_length(Wide x) {
    const auto high = static_cast<std::uint64_t>(x >> 64);
    return high != 0 ? 64 + static_cast<unsigned>(std::bit_width(high))
                     : static_cast<unsigned>(std::bit_width(static_cast<std::uint64_t>(x)));
}

// Every split {A, S - A} of a set S whose parts all touch each other, A holding its lowest part.
template <class F>
void each_split_of_clique(Word s, F&& f) {
    const Word low = s & (~s + 1);
    const Word rest = s ^ low;
    for (Word sub = (rest - 1) & rest;; sub = (sub - 1) & rest) {
        const Word a = low | sub;
        f(a, s ^ a);
        if (sub == 0) return;
    }
}

struct Aborted {};  // another thread failed: unwind quietly

// Runs steps on the threads of a team, the calling thread being thread 0: every thread runs
// step(s, thread), and step s + 1 starts when all have finished step s and between(s) has run
// (on one of them). The first exception stops the work (the threads pass through the steps
// left without working) and is rethrown by run().
class Team {
public:
    explicit Team(std::size_t threads) : threads_(threads) {}
    [[nodiscard]] std::size_t threads() const { return threads_.threads(); }
    [[nodiscard]] bool failed() const { return failed_.load(std::memory_order_relaxed); }

    template <class Step, class Between>
    void run(std::size_t steps, const Step& step, const Between& between) {
        error_ = nullptr;
        failed_.store(false, std::memory_order_relaxed);
        std::size_t finished = 0;
        auto completion = [&]() noexcept {
            if (!failed()) {
                try {
                    between(finished);
                } catch (...) {
                    fail();
                }
            }
            ++finished;
        };
        std::barrier sync(static_cast<std::ptrdiff_t>(threads()), completion);
        threads_.run([&](std::size_t thread) {
            for (std::size_t s = 0; s < steps; ++s) {
                if (!failed()) {
                    try {
                        step(s, thread);
                    } catch (...) {
                        fail();
                    }
                }
                sync.arrive_and_wait();
            }
        });
        if (error_) std::rethrow_exception(error_);
    }

private:
    void fail() {
        const std::lock_guard lock(mutex_);
        if (!error_) error_ = std::current_exception();
        failed_.store(true, std::memory_order_relaxed);
    }

    ThreadTeam threads_;
    std::atomic<bool> failed_{false};
    std::mutex mutex_;
    std::exception_ptr error_;
};

// The trees and sequences of a node, side by side: a child's two counts are one cache line.
struct Counts {
    Wide trees;
    Wide sequences;
};

class DensePass {
public:
    DensePass(const Feasibility& f, Mode mode, std::size_t stored_bytes)
        : team_(std::max<std::size_t>(1, f.graph_settings().threads)),
          settings_(f.graph_settings()),
          graph_(split_graph<Word>(f)),
          algorithm_(algorithm_of(f.graph_settings().generator)),
          parts_(f.part_count()),
          whole_((Word{1} << parts_) - 1),
          index_(zeroed_array<std::uint32_t>(std::size_t{1} << parts_)),
          started_(std::chrono::steady_clock::now()) {
        for (std::size_t t = 0; t < team_.threads(); ++t)
            workers_.push_back(std::make_unique<Worker>(f, mode, t, parts_, started_ + std::chrono::seconds(1)));
        every_split_is_a_task_ = workers_[0]->test.passes_every_split();
        for (PartIndex i = 0; i < parts_; ++i) closed_neighbors_.push_back(graph_.neighbors[i] | (Word{1} << i));
        const std::size_t index = dense_counter_bytes(parts_);
        store_cap_ = stored_bytes;
        if (settings_.memory_limit != 0)
            store_cap_ = std::min(store_cap_, settings_.memory_limit > index ? (settings_.memory_limit - index) / 2 : 0);
    }

    GraphCounts run() {
        if (parts_ == 1) return {1, 0, 1, 1, {}};
        reach();
        return tally();
    }

private:
    struct Worker {
        Worker(const Feasibility& f, Mode mode, std::size_t id, std::size_t parts, std::chrono::steady_clock::time_point first_report)
            : id(id), test(f, mode), found(parts + 1), next_progress(first_report) {}
        std::size_t id;
        TaskTest<Word> test;
        std::vector<std::vector<Node>> found;         // [size]: nodes this thread numbered
        std::vector<StoredTask> tasks;                // of the node it is reaching
        std::vector<LargeArray<StoredTask>> blocks;  // stored tasks
        std::size_t block_size = 0;                   // of the last block
        std::size_t used = 0;                         // of the last block
        std::size_t polls = 0;
        unsigned tree_bits = 0;  // the largest bit lengths of the counts of this level's nodes it tallied
        unsigned sequence_bits = 0;
        std::chrono::steady_clock::time_point next_progress;
    };

    // --- limits ---

    [[noreturn]] void stop(LimitExceeded::Kind kind, const std::string& why) const {
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
        const std::size_t nodes = kind == LimitExceeded::Kind::nodes ? settings_.max_nodes : nodes_.load(std::memory_order_relaxed);
        const std::size_t arcs = hyperarcs_.load(std::memory_order_relaxed);
        throw LimitExceeded(kind, fmt::format("{} after {} nodes and {} hyperarcs in {:.1f} s", why, nodes, arcs, seconds), nodes,
                            arcs, seconds);
    }
    void poll(Worker& w) {
        if (team_.failed()) throw Aborted{};
        if (settings_.stop.interrupted()) stop(LimitExceeded::Kind::interrupted, "interrupted");
        if (settings_.stop.out_of_time()) stop(LimitExceeded::Kind::time, "the time limit was reached");
        const std::size_t nodes = nodes_.load(std::memory_order_relaxed);
        if (settings_.memory_limit != 0 && nodes * counted_node_bytes > settings_.memory_limit)
            stop(LimitExceeded::Kind::memory, fmt::format("the memory limit ({} MB) was reached", settings_.memory_limit >> 20));
        if (w.id == 0 && settings_.progress) {  // the calling thread: the callback need not be thread-safe
            const auto now = std::chrono::steady_clock::now();
            if (now >= w.next_progress) {
                w.next_progress = now + std::chrono::milliseconds(250);
                settings_.progress({nodes, hyperarcs_.load(std::memory_order_relaxed),
                                    std::chrono::duration<double>(now - started_).count(), {}});
            }
        }
    }
    void count_polls(Worker& w, std::size_t work) {
        w.polls += work;
        if (w.polls > poll_mask) {
            w.polls = 0;
            poll(w);
        }
    }

    // --- the levels ---

    // f(begin, end) for chunks of [0, n), each to whichever thread asks first: an eighth of
    // what is left for each thread, so that the chunks shrink towards the end and the threads
    // reach the barrier together, one having been held up or not.
    template <class F>
    void each_chunk(std::size_t n, const F& f) {
        std::size_t begin = next_.load(std::memory_order_relaxed);
        while (begin < n) {
            const std::size_t chunk = std::max<std::size_t>(1, (n - begin) / (8 * team_.threads()));
            if (!next_.compare_exchange_weak(begin, begin + chunk, std::memory_order_relaxed)) continue;
            f(begin, begin + chunk);
            begin = next_.load(std::memory_order_relaxed);
        }
    }
    // The nodes of `level` in chunks.
    template <class F>
    void share(std::span<Node> level, const F& f) {
        each_chunk(level.size(), [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i) {
                if (team_.failed()) throw Aborted{};
                f(level[i]);
            }
        });
    }
    void start_level() { next_.store(0, std::memory_order_relaxed); }

    // The number of a set that is a node (after the first sweep, or numbered in it).
    [[nodiscard]] std::uint32_t number_of(Word s) const { return (index_[s] & number_bits) - 1; }

    // --- the first sweep: which sets are nodes, and their tasks ---

    void reach() {
        levels_.assign(parts_ + 1, {});
        if (every_subset_is_a_node()) {
            number_every_subset();
            return;
        }
        found_levels_.assign(parts_ + 1, {});
        found_levels_[parts_].push_back(Node{whole_, 0, 0, nullptr, Kept::none});
        levels_[parts_] = found_levels_[parts_];
        index_[whole_] = 1;
        nodes_.store(1, std::memory_order_relaxed);
        start_level();
        team_.run(
            parts_ - 1,
            [&](std::size_t step, std::size_t t) { share(levels_[parts_ - step], [&](Node& n) { reach(n, *workers_[t]); }); },
            [&](std::size_t step) {
                const std::size_t below = parts_ - step - 1;  // the next level: every node of it is numbered now
                std::vector<Node>& level = found_levels_[below];
                for (const auto& w : workers_) {
                    std::vector<Node>& found = w->found[below];
                    if (level.empty()) level.swap(found);
                    else level.insert(level.end(), found.begin(), found.end());
                    std::vector<Node>().swap(found);
                }
                // In the order of the sets, so that the nodes a thread takes one after the
                // other have halves near each other in the index.
                std::sort(level.begin(), level.end(), [](const Node& x, const Node& y) { return x.set < y.set; });
                levels_[below] = level;
                start_level();
            });
    }

    // When every split of the whole product is a task, every subset of it is a node, and the
    // first sweep has nothing to find: the sets are numbered as number_below would number them
    // from the whole product (whole - set, in the order of its sub-mask loop), but by that
    // formula and on all threads, in chunks of consecutive sets, each node written straight to
    // its place in its level (levels in increasing order of the sets, as the sweep sorts them).
    // The first sweep, the whole product's number_below on one thread, was a sixth of
    // complete16's pass on two threads (docs/PERFORMANCE.md, "Threads").
    // Under a node or memory limit that all the subsets would exceed, the sweep runs as usual
    // and stops where it always has.
    [[nodiscard]] bool every_subset_is_a_node() const {
        if (!every_split_is_a_task_ || !clique(whole_)) return false;
        const std::size_t nodes = whole_;  // the non-empty subsets
        if (settings_.max_nodes != 0 && nodes > settings_.max_nodes) return false;
        return settings_.memory_limit == 0 || nodes * counted_node_bytes <= settings_.memory_limit;
    }
    void number_every_subset() {
        std::array<std::array<std::uint32_t, max_dense_parts + 1>, max_dense_parts + 1> binomial{};  // [n][k]
        for (std::size_t n = 0; n <= parts_; ++n)
            for (std::size_t k = 0; k <= n; ++k) binomial[n][k] = k == 0 || k == n ? 1 : binomial[n - 1][k - 1] + binomial[n - 1][k];
        // One array in huge pages: as vectors, zeroed in 4 KiB pages by one thread, complete16's
        // levels (2 MB) took ten times as long as numbering them.
        every_node_ = large_array<Node>(whole_ - parts_);
        for (std::size_t size = 2, begin = 0; size <= parts_; begin += binomial[parts_][size++])
            levels_[size] = std::span<Node>(every_node_.get() + begin, binomial[parts_][size]);
        nodes_.store(whole_, std::memory_order_relaxed);
        std::atomic<std::size_t> hyperarcs{0};
        start_level();
        team_.run(
            1,
            [&](std::size_t, std::size_t t) {
                Worker& w = *workers_[t];
                std::size_t tasks = 0;
                // The proper subsets 1 .. whole - 1, as chunks of [0, whole - 1).
                each_chunk(whole_ - 1, [&](std::size_t begin, std::size_t end) {
                    for (Word x = begin + 1; x < end + 1; ++x) {
                        if ((++w.polls & poll_mask) == 0) poll(w);
                        const auto number = static_cast<std::uint32_t>(whole_ - x);
                        index_[x] = (number + 1) | all_below;
                        const std::size_t size = count(x);
                        if (size == 1) continue;
                        // Its rank among the sets of its size in increasing order (colex): the i-th
                        // lowest part p_i counts the C(p_i, i) sets of i parts below p_i.
                        std::size_t rank = 0, i = 0;
                        each(x, [&](PartIndex p) { rank += binomial[p][++i]; });
                        const auto splits_of_clique = (std::uint32_t{1} << (size - 1)) - 1;
                        levels_[size][rank] = Node{x, number, splits_of_clique, nullptr, Kept::every_split};
                        tasks += splits_of_clique;
                    }
                });
                hyperarcs.fetch_add(tasks, std::memory_order_relaxed);
            },
            [](std::size_t) {});
        index_[whole_] = 1 | all_below;
        const auto splits_of_whole = (std::uint32_t{1} << (parts_ - 1)) - 1;
        levels_[parts_].front() = Node{whole_, 0, splits_of_whole, nullptr, Kept::every_split};
        hyperarcs_.store(hyperarcs.load() + splits_of_whole, std::memory_order_relaxed);
    }

    [[nodiscard]] bool clique(Word s) const {
        Word common = s;
        each(s, [&](PartIndex i) { common &= closed_neighbors_[i]; });
        return common == s;
    }

    void reach(Node& node, Worker& w) {
        const Word s = node.set;
        const std::size_t size = count(s);
        const bool all_touch = clique(s);
        const std::uint32_t splits_of_clique = (std::uint32_t{1} << (size - 1)) - 1;
        if (all_touch && every_split_is_a_task_) {
            node.kept = Kept::every_split;
            node.tasks = splits_of_clique;
            if ((std::atomic_ref<std::uint32_t>(index_[s]).load(std::memory_order_relaxed) & all_below) == 0) number_below(s, w);
        } else {
            std::vector<StoredTask>& tasks = w.tasks;
            tasks.clear();
            auto emit = [&](Word a, Word b) {
                if ((++w.polls & poll_mask) == 0) poll(w);
                if (!w.test(a, b)) return;
                const std::uint32_t first = number(a, 0, w);
                tasks.push_back({static_cast<std::uint32_t>(count(a)) << size_shift | first, number(b, 0, w)});
            };
            if (all_touch) each_split_of_clique(s, emit);
            else splits(graph_, algorithm_, s, emit, s != whole_);  // the whole product may be disconnected
            node.tasks = static_cast<std::uint32_t>(tasks.size());
            if (all_touch && node.tasks == splits_of_clique) {
                node.kept = Kept::every_split;
            } else if (StoredTask* out = room(w, tasks.size())) {
                std::copy(tasks.begin(), tasks.end(), out);
                node.kept = Kept::stored;
                node.stored = out;
            }
        }
        hyperarcs_.fetch_add(node.tasks, std::memory_order_relaxed);
    }

    // Where `tasks` stored tasks go, or nowhere (past the cap). Blocks of twice the size of the
    // one before, up to a huge page: a small product takes little, a large one whole pages.
    StoredTask* room(Worker& w, std::size_t tasks) {
        constexpr std::size_t first_block = 1024;
        constexpr std::size_t largest_block = huge_page / sizeof(StoredTask);
        if (w.blocks.empty() || w.used + tasks > w.block_size) {
            const std::size_t size = std::max(tasks, w.blocks.empty() ? first_block : std::min(2 * w.block_size, largest_block));
            const std::size_t bytes = size * sizeof(StoredTask);
            if (stored_bytes_.fetch_add(bytes, std::memory_order_relaxed) + bytes > store_cap_) {
                stored_bytes_.fetch_sub(bytes, std::memory_order_relaxed);
                return nullptr;
            }
            w.blocks.push_back(large_array<StoredTask>(size));
            w.block_size = size;
            w.used = 0;
        }
        StoredTask* out = w.blocks.back().get() + w.used;
        w.used += tasks;
        return out;
    }

    // The number of set x, a node: the next number if it has none yet (its slot is busy while
    // this thread gives it). `flag`: all_below, or 0.
    std::uint32_t number(Word x, std::uint32_t flag, Worker& w) {
        std::atomic_ref<std::uint32_t> slot(index_[x]);
        std::uint32_t v = slot.load(std::memory_order_relaxed);
        if (v == 0 && slot.compare_exchange_strong(v, busy, std::memory_order_relaxed)) {
            const std::size_t n = nodes_.fetch_add(1, std::memory_order_relaxed);
            if (settings_.max_nodes != 0 && n >= settings_.max_nodes) {
                slot.store(0, std::memory_order_relaxed);
                stop(LimitExceeded::Kind::nodes, fmt::format("the node limit ({}) was reached", settings_.max_nodes));
            }
            const auto numbered = static_cast<std::uint32_t>(n);
            slot.store((numbered + 1) | flag, std::memory_order_relaxed);
            const std::size_t size = count(x);
            if (size > 1) w.found[size].push_back(Node{x, numbered, 0, nullptr, Kept::none});
            return numbered;
        }
        for (std::size_t spins = 0; v == busy || v == 0; ++spins) {  // another thread is numbering it
            if ((spins & 0x3FF) == 0x3FF && team_.failed()) throw Aborted{};
            v = slot.load(std::memory_order_relaxed);
        }
        if (flag != 0 && (v & flag) == 0) slot.fetch_or(flag, std::memory_order_relaxed);
        return (v & number_bits) - 1;
    }
    // Every non-empty proper subset of s (its tasks' halves, when all its splits are tasks).
    void number_below(Word s, Worker& w) {
        for (Word x = (s - 1) & s; x != 0; x = (x - 1) & s) {
            number(x, all_below, w);
            if ((++w.polls & poll_mask) == 0) poll(w);
        }
    }

    // --- the second sweep: trees and sequences, children first ---

    // f(number of the first half, of the second, size of the first) for each task.
    template <class F>
    void each_task(const Node& node, Worker& w, const F& f) {
        const Word s = node.set;
        switch (node.kept) {
            case Kept::every_split:
                each_split_of_clique(s, [&](Word a, Word b) { f(number_of(a), number_of(b), count(a)); });
                return;
            case Kept::stored:
                for (std::uint32_t i = 0; i < node.tasks; ++i) {
                    const StoredTask& t = node.stored[i];
                    f(t.first & ((std::uint32_t{1} << size_shift) - 1), t.second, t.first >> size_shift);
                }
                return;
            case Kept::none: {
                auto emit = [&](Word a, Word b) {
                    if ((++w.polls & poll_mask) == 0) poll(w);
                    if (w.test(a, b)) f(number_of(a), number_of(b), count(a));
                };
                splits(graph_, algorithm_, s, emit, s != whole_);
                return;
            }
        }
    }

    GraphCounts tally() {
        counts_ = large_array<Counts>(nodes_.load());
        distance_ = large_array<std::uint8_t>(nodes_.load());
        for (PartIndex i = 0; i < parts_; ++i)
            if (index_[Word{1} << i] != 0) counts_[number_of(Word{1} << i)] = {1, 1};
        const Interleavings<WideNumbers> interleavings(parts_);
        tree_bits_.assign(parts_ + 1, 0);
        sequence_bits_.assign(parts_ + 1, 0);
        tree_bits_[1] = sequence_bits_[1] = 1;
        Level level = prepare(2, interleavings);
        start_level();
        team_.run(
            parts_ - 1,
            [&](std::size_t step, std::size_t t) {
                Worker& w = *workers_[t];
                share(levels_[step + 2], [&](const Node& n) {
                    if (level.narrow) sum<true>(n, w, level);
                    else sum<false>(n, w, level);
                });
            },
            [&](std::size_t step) {
                const std::size_t size = step + 2;
                for (const auto& w : workers_) {
                    tree_bits_[size] = std::max(tree_bits_[size], w->tree_bits);
                    sequence_bits_[size] = std::max(sequence_bits_[size], w->sequence_bits);
                    w->tree_bits = w->sequence_bits = 0;
                }
                if (size < parts_) level = prepare(size + 1, interleavings);
                start_level();
            });
        const Counts& root = counts_[0];
        GraphCounts out{nodes_.load(), hyperarcs_.load(), WideNumbers::to_count(root.trees), WideNumbers::to_count(root.sequences), {}};
        if (root.trees == 0) out.dead_ends = dead_ends();
        return out;
    }

    // What the tally of the nodes of one size needs.
    struct Level {
        std::vector<Wide> interleavings;  // [parts of the first half]
        bool narrow = true;               // every child's counts fit 64 bits
    };
    Level prepare(std::size_t size, const Interleavings<WideNumbers>& interleavings) const {
        Level level;
        level.interleavings.resize(size);
        for (std::size_t first = 1; first < size; ++first) {
            level.interleavings[first] = interleavings(first - 1, size - first - 1);
            level.narrow = level.narrow && tree_bits_[first] <= 64 && sequence_bits_[first] <= 64;
        }
        return level;
    }

    // The counts of a node from its children's. `narrow`: they fit 64 bits, and one multiply
    // gives the 128-bit product of two.
    template <bool narrow>
    void sum(const Node& node, Worker& w, const Level& level) {
        const Counts* counts = counts_.get();
        Wide t = 0, q = 0;
        each_task(node, w, [&](std::uint32_t first, std::uint32_t second, std::size_t first_size) {
            const Counts& x = counts[first];
            const Counts& y = counts[second];
            const Wide c = level.interleavings[first_size];
            if constexpr (narrow) {
                t += static_cast<Wide>(static_cast<std::uint64_t>(x.trees)) * static_cast<std::uint64_t>(y.trees);
                q += static_cast<Wide>(static_cast<std::uint64_t>(x.sequences)) * static_cast<std::uint64_t>(y.sequences) *
                     static_cast<std::uint64_t>(c);
            } else {
                t += x.trees * y.trees;
                q += x.sequences * y.sequences * c;
            }
        });
        count_polls(w, node.tasks);
        if (t == 0) {  // the distance to the nearest dead end, through children without a tree
            unsigned nearest = std::numeric_limits<unsigned>::max();
            each_task(node, w, [&](std::uint32_t first, std::uint32_t second, std::size_t) {
                for (const std::uint32_t child : {first, second})
                    if (counts[child].trees == 0) nearest = std::min<unsigned>(nearest, distance_[child]);
            });
            distance_[node.number] = node.tasks == 0 ? 0 : static_cast<std::uint8_t>(nearest + 1);
        }
        counts_[node.number] = {t, q};
        w.tree_bits = std::max(w.tree_bits, bit_length(t));
        w.sequence_bits = std::max(w.sequence_bits, bit_length(q));
    }

    // --- the diagnosis ---

    // As the depth-first pass: along each task of the root, in the generator's order, its
    // child without a tree (the nearer of two), then from child to child the first one, in the
    // generator's order of the tasks, as near a dead end as any; nearest first, distinct.
    std::vector<PartSet> dead_ends() {
        TaskTest<Word>& test = workers_[0]->test;
        auto no_tree = [&](Word s) { return counts_[number_of(s)].trees == 0; };
        auto distance = [&](Word s) { return distance_[number_of(s)]; };
        auto each_task_in_order = [&](Word s, const auto& f) {
            auto emit = [&](Word a, Word b) {
                if (test(a, b)) f(a, b);
            };
            splits(graph_, algorithm_, s, emit, s != whole_);
        };
        std::unordered_map<Word, Word> links;  // node without a tree -> that child (0: a dead end)
        auto link_of = [&](Word s) {
            const auto found = links.find(s);
            if (found != links.end()) return found->second;
            Word nearest = 0;
            unsigned least = std::numeric_limits<unsigned>::max();
            each_task_in_order(s, [&](Word a, Word b) {
                for (const Word child : {a, b})
                    if (no_tree(child) && distance(child) < least) {
                        least = distance(child);
                        nearest = child;
                    }
            });
            links.emplace(s, nearest);
            return nearest;
        };
        auto end_of = [&](Word s) {
            for (Word next = link_of(s); next != 0; next = link_of(s)) s = next;
            return s;
        };
        std::vector<Word> ends;
        if (levels_[parts_].front().tasks == 0) {
            ends.push_back(whole_);
        } else {
            std::vector<std::pair<unsigned, Word>> found;  // (distance, dead end)
            each_task_in_order(whole_, [&](Word a, Word b) {
                Word via = no_tree(a) ? a : b;
                if (no_tree(a) && no_tree(b) && distance(b) < distance(a)) via = b;
                found.emplace_back(distance(via), end_of(via));
            });
            std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
            for (const auto& f : found)
                if (std::find(ends.begin(), ends.end(), f.second) == ends.end()) ends.push_back(f.second);
        }
        if (ends.size() > GraphCounts::max_dead_ends) ends.resize(GraphCounts::max_dead_ends);
        std::vector<PartSet> out;
        for (const Word e : ends) out.push_back(to_part_set(e));
        return out;
    }

    Team team_;  // first: its threads start while the pass prepares
    const GraphSettings& settings_;
    SplitGraph<Word> graph_;
    Algorithm algorithm_;
    std::size_t parts_;
    Word whole_;
    std::vector<std::unique_ptr<Worker>> workers_;
    bool every_split_is_a_task_ = false;
    std::vector<Word> closed_neighbors_;     // [part]: its neighbours and itself
    LargeArray<std::uint32_t> index_;        // [set]: 0, busy, or its number + 1 (and all_below)
    std::vector<std::span<Node>> levels_;          // [size]: the nodes of more than one part, in
    std::vector<std::vector<Node>> found_levels_;  // those the first sweep found
    LargeArray<Node> every_node_;                  // or number_every_subset's
    LargeArray<Counts> counts_;              // [node]
    LargeArray<std::uint8_t> distance_;      // [node without a tree]: tasks to the nearest dead end
    std::vector<unsigned> tree_bits_;        // [size]: the largest bit length of a node's trees
    std::vector<unsigned> sequence_bits_;    // and sequences
    std::size_t store_cap_ = 0;              // bytes
    std::atomic<std::size_t> stored_bytes_{0};
    std::atomic<std::size_t> nodes_{0};  // numbered so far
    std::atomic<std::size_t> hyperarcs_{0};
    std::atomic<std::size_t> next_{0};  // of the level being worked on: the first node nobody took
    std::chrono::steady_clock::time_point started_;
};

}  // namespace

std::size_t dense_counter_bytes(std::size_t parts) { return sizeof(std::uint32_t) << parts; }  // the index

bool dense_counting_fits(const Feasibility& feasibility) {
    const std::size_t n = feasibility.part_count();
    if (n == 0 || n > max_dense_parts) return false;
    const std::size_t limit = feasibility.graph_settings().memory_limit;
    return limit == 0 || dense_counter_bytes(n) <= limit;
}

GraphCounts count_full_graph_densely(const Feasibility& feasibility, Mode mode, std::size_t stored_bytes) {
    return DensePass(feasibility, mode, stored_bytes).run();
}

}  // namespace aoplan::detail
