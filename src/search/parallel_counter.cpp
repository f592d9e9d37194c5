#include "search/parallel_counter.hpp"

#include <atomic>
#include <chrono>
#include <deque>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "search/counting.hpp"

// The one-thread pass of src/search/graph_counter.cpp, shared by threads: a depth-first pass from the
// whole product in which every node is claimed by the one thread that finds it first. The
// claimer counts the node's hyperarcs and its trees and sequences; a thread that needs a node
// another thread is still counting first finishes the rest of its own work, then helps: it
// walks that node's tasks in another order and counts the children nobody has claimed yet,
// and only then waits. Waiting is only ever on a strictly smaller subassembly, so threads
// cannot wait on each other in a cycle.
//
// Why the counts do not depend on the threads: a node's counts are sums of products of its
// children's counts in exact integers, so the order in which children finish does not matter,
// and each node's hyperarcs are added once, by its claimer. All terms are non-negative, so a
// 128-bit count overflows (and the pass is redone with GMP) exactly when a final count does
// not fit, whatever the order.

namespace aoplan::detail {
namespace {

enum : std::uint8_t { unclaimed = 0, claimed = 1, finished = 2 };

// Where a node's state and counts live. The counts are written by the claimer before it
// stores `finished` (release) and read by others after they load it (acquire).
template <class Number>
struct Slot {
    std::atomic<std::uint8_t>* state = nullptr;
    Number* trees = nullptr;
    Number* sequences = nullptr;
};

// Products of up to 20 parts: a slot for every subset, claimed by a compare-and-swap. The
// counts are arrays that are not initialised (pages the pass never touches cost nothing).
template <class Number>
class DenseNodes {
public:
    static constexpr bool hashed = false;
    explicit DenseNodes(std::size_t parts)
        : states_(new std::atomic<std::uint8_t>[std::size_t{1} << parts]),
          trees_(new Number[std::size_t{1} << parts]),
          sequences_(new Number[std::size_t{1} << parts]) {}
    std::pair<Slot<Number>, bool> acquire(Word w) {
        std::atomic<std::uint8_t>& state = states_[w];
        const Slot<Number> slot{&state, &trees_[w], &sequences_[w]};
        std::uint8_t expected = unclaimed;
        if (state.load(std::memory_order_acquire) != unclaimed ||
            !state.compare_exchange_strong(expected, claimed, std::memory_order_acq_rel))
            return {slot, false};
        nodes_.fetch_add(1, std::memory_order_relaxed);
        return {slot, true};
    }
    [[nodiscard]] std::size_t nodes() const { return nodes_.load(std::memory_order_relaxed); }

private:
    std::unique_ptr<std::atomic<std::uint8_t>[]> states_;
    std::unique_ptr<Number[]> trees_;
    std::unique_ptr<Number[]> sequences_;
    std::atomic<std::size_t> nodes_{0};
};

inline std::uint64_t mixed(std::uint64_t x) {  // splitmix64's finaliser: every bit matters
    x ^= x >> 30;
    x *= 0xBF58476D1CE4E5B9ULL;
    x ^= x >> 27;
    x *= 0x94D049BB133111EBULL;
    return x ^ (x >> 31);
}
inline std::uint64_t hash_of(Word w) { return mixed(w); }
inline std::uint64_t hash_of(const Bits4& b) { return mixed(BitsHash<4>{}(b)); }
inline std::uint64_t hash_of(const PartSet& s) { return mixed(std::hash<PartSet>{}(s)); }

// Larger products: the nodes spread over shards by hash, each shard an open-addressing index
// under its own lock and a deque of records (a deque never moves what it holds). An index
// entry holds the key and its record's address, so a lookup touches one entry and one record.
template <class Set, class Number>
class ShardedNodes {
public:
    ShardedNodes() : shards_(new Shard[shard_count]) {}
    static constexpr bool hashed = true;  // a worker may remember what it looked up
    std::pair<Slot<Number>, bool> acquire(const Set& s) { return acquire(s, hash_of(s)); }
    std::pair<Slot<Number>, bool> acquire(const Set& s, std::uint64_t h) {
        Shard& shard = shards_[h >> (64 - shard_bits)];
        const std::lock_guard lock(shard.mutex);
        if (2 * (shard.used + 1) > shard.entries.size()) grow(shard);
        Entry& e = shard.entries[place(shard, s, h)];
        if (e.record) return {slot(*e.record), false};
        Record& r = shard.records.emplace_back();
        r.state.store(claimed, std::memory_order_relaxed);  // published by the lock
        e.key = s;
        e.record = &r;
        ++shard.used;
        nodes_.fetch_add(1, std::memory_order_relaxed);
        return {slot(r), true};
    }
    [[nodiscard]] std::size_t nodes() const { return nodes_.load(std::memory_order_relaxed); }

private:
    static constexpr unsigned shard_bits = 6;
    static constexpr std::size_t shard_count = std::size_t{1} << shard_bits;
    struct Record {
        std::atomic<std::uint8_t> state{unclaimed};
        Number trees{};
        Number sequences{};
    };
    struct Entry {
        Set key{};
        Record* record = nullptr;  // none: the entry is free
    };
    struct Shard {
        std::mutex mutex;
        std::vector<Entry> entries = std::vector<Entry>(16);
        std::size_t used = 0;
        std::deque<Record> records;
    };
    static Slot<Number> slot(Record& r) { return {&r.state, &r.trees, &r.sequences}; }
    static std::size_t place(const Shard& shard, const Set& s, std::uint64_t h) {
        const std::size_t mask = shard.entries.size() - 1;
        std::size_t i = static_cast<std::size_t>(h) & mask;
        while (shard.entries[i].record && !(shard.entries[i].key == s)) i = (i + 1) & mask;
        return i;
    }
    static void grow(Shard& shard) {
        std::vector<Entry> old(shard.entries.size() * 2);
        old.swap(shard.entries);
        for (Entry& e : old)
            if (e.record) shard.entries[place(shard, e.key, hash_of(e.key))] = std::move(e);
    }
    std::unique_ptr<Shard[]> shards_;
    std::atomic<std::size_t> nodes_{0};
};

struct Aborted {};  // another thread failed: unwind quietly

template <class Set, class Nodes, class Numbers>
class ParallelPass {
    using Number = typename Numbers::Number;

public:
    template <class... Args>
    ParallelPass(const Feasibility& f, Mode mode, const SplitGraph<Set>& g, std::size_t threads, Args... nodes_args)
        : feasibility_(f),
          mode_(mode),
          settings_(f.graph_settings()),
          graph_(g),
          algorithm_(algorithm_of(f.graph_settings().generator)),
          threads_(threads),
          nodes_(nodes_args...),
          interleavings_(f.part_count()),
          started_(std::chrono::steady_clock::now()) {}

    GraphCounts run(const Set& root) {
        const Slot<Number> slot = nodes_.acquire(root).first;
        std::vector<std::unique_ptr<Worker>> workers;
        for (std::size_t t = 0; t < threads_; ++t) workers.push_back(std::make_unique<Worker>(*this, t));
        {
            std::vector<std::jthread> others;
            try {
                for (std::size_t t = 1; t < threads_; ++t)
                    others.emplace_back([&, t] { guarded([&] { workers[t]->help(root, slot); }); });
            } catch (...) {  // no thread to be had: those started would wait for the root forever
                abort_.store(true, std::memory_order_relaxed);
                throw;
            }
            guarded([&] { workers[0]->compute(root, slot); });
        }
        if (error_) std::rethrow_exception(error_);
        return {nodes_.nodes(), hyperarcs_.load(), Numbers::to_count(*slot.trees), Numbers::to_count(*slot.sequences)};
    }

private:
    template <class F>
    void guarded(F&& f) {
        try {
            f();
        } catch (const Aborted&) {
        } catch (...) {
            const std::lock_guard lock(error_mutex_);
            if (!error_) error_ = std::current_exception();
            abort_.store(true, std::memory_order_relaxed);
        }
    }

    struct Task {
        Set first, second;
        Slot<Number> a, b;
    };

    class Worker {
    public:
        Worker(ParallelPass& pass, std::size_t id)
            : pass_(pass),
              id_(id),
              test_(pass.feasibility_, pass.mode_),
              buffers_(pass.feasibility_.part_count() + 1),
              next_progress_(pass.started_ + std::chrono::seconds(1)) {}

        // Counts a node this thread has claimed.
        void compute(const Set& s, const Slot<Number>& slot) {
            const std::size_t size = count(s);
            if (size == 1) {
                Numbers::one(*slot.trees);
                Numbers::one(*slot.sequences);
                slot.state->store(finished, std::memory_order_release);
                return;
            }
            // A buffer per size: the nodes on one thread's path have different sizes.
            std::vector<Task>& tasks = buffers_[size];
            collect(s, tasks);
            pass_.hyperarcs_.fetch_add(tasks.size(), std::memory_order_relaxed);
            for (Task& t : tasks) {
                t.a = claim(t.first);
                t.b = claim(t.second);
            }
            for (const Task& t : tasks) {
                finish(t.first, t.a);
                finish(t.second, t.b);
            }
            Number trees{}, sequences{};
            for (const Task& t : tasks) {
                if (Numbers::zero(*t.a.trees) || Numbers::zero(*t.b.trees)) continue;
                Numbers::add_product(trees, *t.a.trees, *t.b.trees);
                const Number c = pass_.interleavings_(count(t.first) - 1, count(t.second) - 1);
                Numbers::add_product(sequences, *t.a.sequences, *t.b.sequences, c, scratch_);
            }
            *slot.trees = std::move(trees);
            *slot.sequences = std::move(sequences);
            slot.state->store(finished, std::memory_order_release);
        }

        // Helps with a node another thread has claimed, then waits until it is finished.
        void help(const Set& s, const Slot<Number>& slot) {
            if (slot.state->load(std::memory_order_acquire) == finished) return;
            std::vector<Task>& tasks = buffers_[count(s)];
            collect(s, tasks);
            // Start where the claimer (which goes in order) will be last.
            const std::size_t n = tasks.size();
            const std::size_t start = n * id_ / pass_.threads_;
            for (std::size_t k = 0; k < n; ++k) {
                const Task& t = tasks[(start + k) % n];
                for (const Set* half : {&t.first, &t.second}) {
                    const Slot<Number> h = claim(*half);
                    if (h.state->load(std::memory_order_acquire) != finished) help(*half, h);
                }
            }
            for (std::size_t spins = 0; slot.state->load(std::memory_order_acquire) != finished; ++spins) {
                if ((spins & 0x3FF) == 0) poll();
                std::this_thread::yield();
            }
        }

    private:
        Slot<Number> claim(const Set& s) {
            auto [slot, mine] = acquire(s);
            if (mine) {
                if (pass_.settings_.max_nodes != 0 && pass_.nodes_.nodes() > pass_.settings_.max_nodes)
                    stop(LimitExceeded::Kind::nodes, fmt::format("the node limit ({}) was reached", pass_.settings_.max_nodes));
                compute(s, slot);
            }
            return slot;
        }
        // Small nodes are looked up again and again, by both threads: a private direct-mapped
        // memory of the last lookups saves taking a shard's lock (slots never move).
        std::pair<Slot<Number>, bool> acquire(const Set& s) {
            if constexpr (Nodes::hashed) {
                const std::uint64_t h = hash_of(s);
                Remembered& r = remembered_[static_cast<std::size_t>(h) & (remembered_.size() - 1)];
                if (r.slot.state && r.key == s) return {r.slot, false};
                const auto found = pass_.nodes_.acquire(s, h);
                r.key = s;
                r.slot = found.first;
                return found;
            } else {
                return pass_.nodes_.acquire(s);
            }
        }
        void finish(const Set& s, const Slot<Number>& slot) {
            if (slot.state->load(std::memory_order_acquire) != finished) help(s, slot);
        }
        void collect(const Set& s, std::vector<Task>& tasks) {
            tasks.clear();
            auto emit = [&](const Set& a, const Set& b) {
                if ((++polls_ & 0x3FFF) == 0) poll();
                if (test_(a, b)) tasks.push_back({a, b, {}, {}});
            };
            splits(pass_.graph_, pass_.algorithm_, s, emit);
        }

        void poll() {
            if (pass_.abort_.load(std::memory_order_relaxed)) throw Aborted{};
            const GraphSettings& settings = pass_.settings_;
            if (settings.stop.interrupted()) stop(LimitExceeded::Kind::interrupted, "interrupted");
            if (settings.stop.out_of_time()) stop(LimitExceeded::Kind::time, "the time limit was reached");
            if (settings.memory_limit != 0 && pass_.nodes_.nodes() * counted_node_bytes > settings.memory_limit)
                stop(LimitExceeded::Kind::memory, fmt::format("the memory limit ({} MB) was reached", settings.memory_limit >> 20));
            if (id_ == 0 && settings.progress) {  // the calling thread: the callback need not be thread-safe
                const auto now = std::chrono::steady_clock::now();
                if (now >= next_progress_) {
                    next_progress_ = now + std::chrono::milliseconds(250);
                    settings.progress({pass_.nodes_.nodes(), pass_.hyperarcs_.load(std::memory_order_relaxed),
                                       std::chrono::duration<double>(now - pass_.started_).count(), {}});
                }
            }
        }
        [[noreturn]] void stop(LimitExceeded::Kind kind, const std::string& why) const {
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - pass_.started_).count();
            std::size_t nodes = pass_.nodes_.nodes();
            if (kind == LimitExceeded::Kind::nodes) nodes = pass_.settings_.max_nodes;  // the one past it is not built
            const std::size_t arcs = pass_.hyperarcs_.load(std::memory_order_relaxed);
            throw LimitExceeded(kind, fmt::format("{} after {} nodes and {} hyperarcs in {:.1f} s", why, nodes, arcs, seconds),
                                nodes, arcs, seconds);
        }

        struct Remembered {
            Set key{};
            Slot<Number> slot;  // no state: empty
        };
        ParallelPass& pass_;
        std::size_t id_;
        std::vector<Remembered> remembered_ = std::vector<Remembered>(Nodes::hashed ? std::size_t{1} << 14 : 1);
        TaskTest<Set> test_;
        std::vector<std::vector<Task>> buffers_;  // [size of the node]; sized once
        Number scratch_{};
        std::size_t polls_ = 0;
        std::chrono::steady_clock::time_point next_progress_;
    };

    const Feasibility& feasibility_;
    Mode mode_;
    const GraphSettings& settings_;
    const SplitGraph<Set>& graph_;
    Algorithm algorithm_;
    std::size_t threads_;
    Nodes nodes_;
    Interleavings<Numbers> interleavings_;
    std::chrono::steady_clock::time_point started_;
    std::atomic<std::size_t> hyperarcs_{0};
    std::atomic<bool> abort_{false};
    std::mutex error_mutex_;
    std::exception_ptr error_;
};

template <class Set, template <class> class Nodes, class... Args>
GraphCounts count_with(const Feasibility& f, Mode mode, std::size_t threads, const Set& root, Args... args) {
    const SplitGraph<Set> g = split_graph<Set>(f);
    try {
        using N = Nodes<WideNumbers::Number>;
        return ParallelPass<Set, N, WideNumbers>(f, mode, g, threads, args...).run(root);
    } catch (const Overflow&) {
        using N = Nodes<GmpNumbers::Number>;
        return ParallelPass<Set, N, GmpNumbers>(f, mode, g, threads, args...).run(root);
    }
}

template <class Number>
using WordShards = ShardedNodes<Word, Number>;
template <class Number>
using Bits4Shards = ShardedNodes<Bits4, Number>;
template <class Number>
using PartSetShards = ShardedNodes<PartSet, Number>;

}  // namespace

GraphCounts count_full_graph_in_parallel(const Feasibility& feasibility, Mode mode, std::size_t threads) {
    const std::size_t n = feasibility.part_count();
    if (n <= 20) return count_with<Word, DenseNodes>(feasibility, mode, threads, (Word{1} << n) - 1, n);
    if (n <= 64) return count_with<Word, WordShards>(feasibility, mode, threads, n == 64 ? ~Word{0} : (Word{1} << n) - 1);
    if (n <= 256) return count_with<Bits4, Bits4Shards>(feasibility, mode, threads, to_bits<4>(PartSet::first(n)));
    return count_with<PartSet, PartSetShards>(feasibility, mode, threads, PartSet::first(n));
}

}  // namespace aoplan::detail
