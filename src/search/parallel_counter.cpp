#include "search/parallel_counter.hpp"

#include <atomic>
#include <chrono>
#include <algorithm>
#include <limits>
#include <cstdlib>
#include <exception>
#include <memory>
#include <mutex>
#include <new>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "search/counting.hpp"
#include "search/huge_pages.hpp"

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
//
// What two threads lose is what they share, not work done twice: a helper re-splits only the
// few nodes it waits on (measured before helpers claimed before helping: 0.3 % of the
// hyperarcs of grid 5x5 split again, a fifth of complete16's). So
// nothing a thread writes per task or per node lies on a cache line the other reads
// (docs/PERFORMANCE.md, "Threads"): a lookup of a node already there takes no lock and writes
// nothing shared (the shard locks were a quarter of the time on grid 5x5 when every lookup took
// one), the records of the nodes a thread claims are in memory of its own, its tallies are its
// own, and its task buffers hold a reference to each child's record (they held copies of five
// pointers, 96 bytes a task, which two threads streaming through at once paid for in complete16).

namespace aoplan::detail {
namespace {

enum : std::uint8_t { unclaimed = 0, claimed = 1, finished = 2 };

// What a node table gives the pass, by a `Ref` (Nodes::Ref) that acquire() returns: the node's
// state, its counts (written by the claimer before it stores `finished`, release, and read by
// others after they load it, acquire) and, for the diagnosis of a node without a tree
// (GraphCounts::dead_ends), its child without a tree nearest a dead end (none: the empty set)
// and the tasks to that end.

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

// A line of its own for what one thread writes often and others read (a shard's lock, a
// worker): 128 bytes, since some processors fetch lines in pairs.
inline constexpr std::size_t line = 128;

// The lock of an insertion (or of an index outgrown, rarer): held for a few dozen instructions,
// so a thread that finds it taken spins on it rather than sleeping and being woken by the kernel.
class SpinLock {
public:
    void lock() {
        while (taken_.exchange(true, std::memory_order_acquire))
            for (std::size_t spins = 1; taken_.load(std::memory_order_relaxed); ++spins)
                if (spins % 64 == 0) std::this_thread::yield();
    }
    void unlock() { taken_.store(false, std::memory_order_release); }

private:
    std::atomic<bool> taken_{false};
};

// The memory of one worker for one pass: the records of the nodes it claims and the shard
// indexes it grows, kept to the end of the pass. A first block of 256 KiB in small pages (a
// small product touches a few of them: a huge page to zero cost random60 more than its page
// faults), then blocks of 2 MiB in transparent huge pages where the system gives them
// (madvise). In blocks from malloc, the 4 KiB pages faulted in (and given back at the end, to
// fault in again the next pass) took a quarter of random40's CPU on one thread and more on two,
// whose faults contend in the kernel (docs/PERFORMANCE.md, "Threads"). Only trivially
// destructible things, or things whose owner destroys them.
class Arena {
public:
    Arena() = default;
    Arena(const Arena&) = delete;
    Arena& operator=(const Arena&) = delete;
    ~Arena() {
        for (void* b : blocks_) std::free(b);
    }
    void* take(std::size_t bytes, std::size_t align) {
        std::size_t at = (used_ + align - 1) & ~(align - 1);
        if (blocks_.empty() || at + bytes > size_) {
            const bool first = blocks_.empty() && bytes <= first_block;
            const std::size_t size = first ? first_block : whole_huge_pages(std::max(bytes, huge_page));
            void* p = first ? std::aligned_alloc(line, size) : allocate_large(size);  // huge pages (search/huge_pages.hpp)
            if (!p) throw std::bad_alloc();
            blocks_.push_back(p);
            size_ = size;
            at = 0;
        }
        used_ = at + bytes;
        return static_cast<char*>(blocks_.back()) + at;
    }

private:
    static constexpr std::size_t first_block = std::size_t{256} << 10;
    std::vector<void*> blocks_;
    std::size_t size_ = 0;  // of the last block
    std::size_t used_ = 0;  // of the last block
};

// Larger products: the nodes spread over shards by hash, each an open-addressing index of
// (hash, record) entries. A lookup takes no lock: it reads the shard's current index (an index
// outgrown stays valid, and is kept to the end, for lookups already in it) and compares the
// hash and then the record's key, which is written before the entry is published. Only an
// insertion locks the shard, looks again and adds the record, which the inserting thread —
// the node's claimer — takes from its own memory (Local), so a record's cache lines are only
// ever written by one thread.
template <class Set, class Number>
class ShardedNodes {
    struct Record {
        std::atomic<std::uint8_t> state{claimed};
        std::uint32_t distance = 0;
        Set key{};
        Set link{};
        Number trees{};
        Number sequences{};
    };

public:
    using Ref = Record*;
    // The records of the nodes one worker claimed, in blocks that never move.
    class Local {
    public:
        Local() = default;
        Local(const Local&) = delete;
        Local& operator=(const Local&) = delete;
        ~Local() {
            if constexpr (!std::is_trivially_destructible_v<Record>)
                for (Record* r : made_) r->~Record();
        }
        Record* make(const Set& key) {
            Record* r = new (arena_.take(sizeof(Record), alignof(Record))) Record;
            if constexpr (!std::is_trivially_destructible_v<Record>) {
                try {
                    made_.push_back(r);
                } catch (...) {
                    r->~Record();
                    throw;
                }
            }
            r->key = key;
            return r;
        }
        Arena& arena() { return arena_; }

    private:
        Arena arena_;
        std::vector<Record*> made_;  // to destroy, where a record's numbers or key own memory
    };

    ShardedNodes() : shards_(new Shard[shard_count]) {}
    std::pair<Ref, bool> acquire(const Set& s, std::uint64_t h, Local& local) {
        Shard& shard = shards_[h >> (64 - shard_bits)];
        if (Record* r = find(*shard.index.load(std::memory_order_acquire), s, h).second) return {r, false};
        const std::lock_guard lock(shard.lock);
        Index* index = shard.index.load(std::memory_order_relaxed);
        if (2 * (shard.used + 1) > index->size) index = grow(shard, local.arena());
        const auto [at, found] = find(*index, s, h);
        if (found) return {found, false};  // inserted since the look without the lock
        Record* r = local.make(s);
        at->hash.store(h, std::memory_order_relaxed);
        at->record.store(r, std::memory_order_release);
        ++shard.used;
        return {r, true};
    }
    static std::atomic<std::uint8_t>& state(Ref r) { return r->state; }
    static Number& trees(Ref r) { return r->trees; }
    static Number& sequences(Ref r) { return r->sequences; }
    static Set& link(Ref r) { return r->link; }
    static std::uint32_t& distance(Ref r) { return r->distance; }

private:
    static constexpr unsigned shard_bits = 6;
    static constexpr std::size_t shard_count = std::size_t{1} << shard_bits;
    struct Entry {
        std::atomic<std::uint64_t> hash{0};
        std::atomic<Record*> record{nullptr};  // none: the entry is free
    };
    struct Index {
        explicit Index(std::size_t n) : size(n), owned(new Entry[n]), entries(owned.get()) {}  // the first, small
        Index(std::size_t n, Arena& arena)
            : size(n), entries(std::uninitialized_value_construct_n(static_cast<Entry*>(arena.take(n * sizeof(Entry), alignof(Entry))), n) - n) {}
        std::size_t size;  // a power of two
        std::unique_ptr<Entry[]> owned;
        Entry* entries;  // owned, or in the arena of the worker that outgrew the one before
    };
    // The index, which every lookup reads, on a line apart from the lock, which every insertion
    // writes.
    struct alignas(line) Shard {
        std::atomic<Index*> index{nullptr};
        alignas(line) SpinLock lock;
        std::size_t used = 0;                        // under the lock
        std::vector<std::unique_ptr<Index>> indexes;  // the current one last; under the lock
        Shard() { index.store(indexes.emplace_back(std::make_unique<Index>(16)).get(), std::memory_order_relaxed); }
    };
    // The entry holding s, or the free entry where it would go (and no record).
    static std::pair<Entry*, Record*> find(const Index& index, const Set& s, std::uint64_t h) {
        const std::size_t mask = index.size - 1;
        for (std::size_t i = static_cast<std::size_t>(h) & mask;; i = (i + 1) & mask) {
            Entry& e = index.entries[i];
            Record* r = e.record.load(std::memory_order_acquire);
            if (!r) return {&e, nullptr};
            if (e.hash.load(std::memory_order_relaxed) == h && r->key == s) return {&e, r};
        }
    }
    static Index* grow(Shard& shard, Arena& arena) {
        const Index& old = *shard.indexes.back();
        auto bigger = std::make_unique<Index>(old.size * 2, arena);
        for (std::size_t k = 0; k < old.size; ++k)
            if (Record* r = old.entries[k].record.load(std::memory_order_relaxed)) {
                const std::uint64_t h = old.entries[k].hash.load(std::memory_order_relaxed);
                Entry* at = find(*bigger, r->key, h).first;
                at->hash.store(h, std::memory_order_relaxed);
                at->record.store(r, std::memory_order_relaxed);
            }
        Index* index = shard.indexes.emplace_back(std::move(bigger)).get();
        shard.index.store(index, std::memory_order_release);  // its entries with it
        return index;
    }
    std::unique_ptr<Shard[]> shards_;
};

struct Aborted {};  // another thread failed: unwind quietly

template <class Set, class Nodes, class Numbers>
class ParallelPass {
    using Number = typename Numbers::Number;
    using Ref = typename Nodes::Ref;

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
        root_ = root;
        for (std::size_t t = 0; t < threads_; ++t) workers_.push_back(std::make_unique<Worker>(*this, t));
        const Ref r = workers_[0]->claim_root(root);
        {
            std::vector<std::jthread> others;
            try {
                for (std::size_t t = 1; t < threads_; ++t)
                    others.emplace_back([&, t] { guarded([&] { workers_[t]->help(root, r); }); });
            } catch (...) {  // no thread to be had: those started would wait for the root forever
                abort_.store(true, std::memory_order_relaxed);
                throw;
            }
            guarded([&] { workers_[0]->compute(root, r); });
        }
        if (error_) std::rethrow_exception(error_);
        GraphCounts out{nodes(), hyperarcs(), Numbers::to_count(nodes_.trees(r)), Numbers::to_count(nodes_.sequences(r)), {}};
        if (Numbers::zero(nodes_.trees(r))) out.dead_ends = dead_ends(root, r, workers_[0]->tasks_of(root));
        return out;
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
    // The workers' tallies: exact once they are done, near enough for progress and limits before.
    [[nodiscard]] std::size_t nodes() const {
        std::size_t n = 0;
        for (const auto& w : workers_) n += w->nodes();
        return n;
    }
    [[nodiscard]] std::size_t hyperarcs() const {
        std::size_t n = 0;
        for (const auto& w : workers_) n += w->hyperarcs();
        return n;
    }

    struct Task {
        Set first, second;
        Ref a, b;
    };

    class alignas(line) Worker {
    public:
        Worker(ParallelPass& pass, std::size_t id)
            : pass_(pass),
              nodes_(pass.nodes_),
              id_(id),
              test_(pass.feasibility_, pass.mode_),
              buffers_(pass.feasibility_.part_count() + 1),
              next_progress_(pass.started_ + std::chrono::seconds(1)) {}

        // The whole product, claimed before the threads start; or a node counted already.
        Ref claim_root(const Set& root) { return acquire(root).first; }
        Ref look_up(const Set& s) { return acquire(s).first; }

        // Counts a node this thread has claimed.
        void compute(const Set& s, Ref r) {
            const std::size_t size = count(s);
            if (size == 1) {
                nodes_.link(r) = Set{};
                nodes_.distance(r) = 0;
                Numbers::one(nodes_.trees(r));
                Numbers::one(nodes_.sequences(r));
                nodes_.state(r).store(finished, std::memory_order_release);
                return;
            }
            // A buffer per size: the nodes on one thread's path have different sizes.
            std::vector<Task>& tasks = buffers_[size];
            collect(s, tasks);
            tally(hyperarcs_, tasks.size());
            for (Task& t : tasks) {
                t.a = claim(t.first);
                t.b = claim(t.second);
            }
            for (const Task& t : tasks) {
                finish(t.first, t.a);
                finish(t.second, t.b);
            }
            Number trees{}, sequences{};
            Set nearest{};
            std::uint32_t distance = std::numeric_limits<std::uint32_t>::max();
            for (const Task& t : tasks) {
                if (Numbers::zero(nodes_.trees(t.a)) || Numbers::zero(nodes_.trees(t.b))) {
                    for (const auto& [half, at] : {std::pair{&t.first, t.a}, std::pair{&t.second, t.b}})
                        if (Numbers::zero(nodes_.trees(at)) && nodes_.distance(at) < distance) {
                            distance = nodes_.distance(at);
                            nearest = *half;
                        }
                    continue;
                }
                Numbers::add_product(trees, nodes_.trees(t.a), nodes_.trees(t.b));
                const Number c = pass_.interleavings_(count(t.first) - 1, count(t.second) - 1);
                Numbers::add_product(sequences, nodes_.sequences(t.a), nodes_.sequences(t.b), c, scratch_);
            }
            nodes_.link(r) = Numbers::zero(trees) ? nearest : Set{};
            nodes_.distance(r) = Numbers::zero(trees) && !(nearest == Set{}) ? distance + 1 : 0;
            nodes_.trees(r) = std::move(trees);
            nodes_.sequences(r) = std::move(sequences);
            nodes_.state(r).store(finished, std::memory_order_release);
        }
        const std::vector<Task>& tasks_of(const Set& s) const { return buffers_[count(s)]; }

        // Helps with a node another thread has claimed, then waits until it is finished.
        void help(const Set& s, Ref r) {
            if (nodes_.state(r).load(std::memory_order_acquire) == finished) return;
            std::vector<Task>& tasks = buffers_[count(s)];
            collect(s, tasks);
            // Start where the claimer (which goes in order) will be last.
            const std::size_t n = tasks.size();
            const std::size_t start = n * id_ / pass_.threads_;
            // As compute: first every child nobody has claimed, then the help of those others count.
            for (std::size_t k = 0; k < n; ++k) {
                Task& t = tasks[(start + k) % n];
                t.a = claim(t.first);
                t.b = claim(t.second);
            }
            for (std::size_t k = 0; k < n; ++k) {
                const Task& t = tasks[(start + k) % n];
                finish(t.first, t.a);
                finish(t.second, t.b);
            }
            for (std::size_t spins = 0; nodes_.state(r).load(std::memory_order_acquire) != finished; ++spins) {
                if ((spins & 0x3FF) == 0) poll();
                std::this_thread::yield();
            }
        }
        [[nodiscard]] std::size_t nodes() const { return nodes_claimed_.load(std::memory_order_relaxed); }
        [[nodiscard]] std::size_t hyperarcs() const { return hyperarcs_.load(std::memory_order_relaxed); }

    private:
        Ref claim(const Set& s) {
            const auto [r, mine] = acquire(s);
            if (mine) compute(s, r);
            return r;
        }
        // Small nodes are looked up again and again: a private direct-mapped memory of the last
        // lookups saves a probe of the shared index (records never move).
        std::pair<Ref, bool> acquire(const Set& s) {
            const std::uint64_t h = hash_of(s);
            Remembered* m = &remembered_[static_cast<std::size_t>(h) & (remembered_.size() - 1)];
            if (m->ref && m->key == s) return {m->ref, false};
            const auto found = nodes_.acquire(s, h, local_);
            *m = {s, found.first};
            if (found.second) {
                tally(nodes_claimed_, 1);
                const std::size_t most = pass_.settings_.max_nodes;
                if (most != 0 && pass_.limited_nodes_.fetch_add(1, std::memory_order_relaxed) + 1 > most)
                    stop(LimitExceeded::Kind::nodes, fmt::format("the node limit ({}) was reached", most));
            }
            return found;
        }
        // Only this worker writes its tallies: no read-modify-write, others read them now and then.
        static void tally(std::atomic<std::size_t>& counter, std::size_t n) {
            counter.store(counter.load(std::memory_order_relaxed) + n, std::memory_order_relaxed);
        }
        void finish(const Set& s, Ref r) {
            if (nodes_.state(r).load(std::memory_order_acquire) != finished) help(s, r);
        }
        void collect(const Set& s, std::vector<Task>& tasks) {
            tasks.clear();
            auto emit = [&](const Set& a, const Set& b) {
                if ((++polls_ & 0x3FFF) == 0) poll();
                if (test_(a, b)) tasks.push_back({a, b, {}, {}});
            };
            splits(pass_.graph_, pass_.algorithm_, s, emit, !(s == pass_.root_));  // below the root, halves of splits
        }

        void poll() {
            if (pass_.abort_.load(std::memory_order_relaxed)) throw Aborted{};
            const GraphSettings& settings = pass_.settings_;
            if (settings.stop.interrupted()) stop(LimitExceeded::Kind::interrupted, "interrupted");
            if (settings.stop.out_of_time()) stop(LimitExceeded::Kind::time, "the time limit was reached");
            if (settings.memory_limit != 0 && pass_.nodes() * counted_node_bytes > settings.memory_limit)
                stop(LimitExceeded::Kind::memory, fmt::format("the memory limit ({} MB) was reached", settings.memory_limit >> 20));
            if (id_ == 0 && settings.progress) {  // the calling thread: the callback need not be thread-safe
                const auto now = std::chrono::steady_clock::now();
                if (now >= next_progress_) {
                    next_progress_ = now + std::chrono::milliseconds(250);
                    settings.progress({pass_.nodes(), pass_.hyperarcs(), std::chrono::duration<double>(now - pass_.started_).count(), {}});
                }
            }
        }
        [[noreturn]] void stop(LimitExceeded::Kind kind, const std::string& why) const {
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - pass_.started_).count();
            std::size_t nodes = pass_.nodes();
            if (kind == LimitExceeded::Kind::nodes) nodes = pass_.settings_.max_nodes;  // the one past it is not built
            const std::size_t arcs = pass_.hyperarcs();
            throw LimitExceeded(kind, fmt::format("{} after {} nodes and {} hyperarcs in {:.1f} s", why, nodes, arcs, seconds),
                                nodes, arcs, seconds);
        }

        struct Remembered {
            Set key{};
            Ref ref{};  // none: empty
        };
        ParallelPass& pass_;
        Nodes& nodes_;
        std::size_t id_;
        typename Nodes::Local local_;
        std::vector<Remembered> remembered_ = std::vector<Remembered>(std::size_t{1} << 14);
        TaskTest<Set> test_;
        std::vector<std::vector<Task>> buffers_;  // [size of the node]; sized once
        Number scratch_{};
        std::size_t polls_ = 0;
        std::chrono::steady_clock::time_point next_progress_;
        std::atomic<std::size_t> nodes_claimed_{0};
        std::atomic<std::size_t> hyperarcs_{0};
    };

    // As the one-thread pass: one dead end along each task of the root (the calling thread
    // counted the root, so its buffer holds the root's tasks), nearest first.
    std::vector<PartSet> dead_ends(const Set& root, Ref root_ref, const std::vector<Task>& root_tasks) {
        auto end_of = [&](Set s, Ref at) {
            for (; !(nodes_.link(at) == Set{}); at = workers_[0]->look_up(s)) s = nodes_.link(at);
            return s;
        };
        std::vector<Set> ends;
        if (nodes_.link(root_ref) == Set{}) {
            ends.push_back(root);
        } else {
            std::vector<std::pair<std::uint32_t, Set>> found;  // (distance, dead end)
            for (const Task& t : root_tasks) {
                const bool a = Numbers::zero(nodes_.trees(t.a)), b = Numbers::zero(nodes_.trees(t.b));
                const bool via_b = !a || (b && nodes_.distance(t.b) < nodes_.distance(t.a));
                const Ref via = via_b ? t.b : t.a;
                found.emplace_back(nodes_.distance(via), end_of(via_b ? t.second : t.first, via));
            }
            std::stable_sort(found.begin(), found.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
            for (const auto& f : found)
                if (std::find(ends.begin(), ends.end(), f.second) == ends.end()) ends.push_back(f.second);
        }
        if (ends.size() > GraphCounts::max_dead_ends) ends.resize(GraphCounts::max_dead_ends);
        std::vector<PartSet> out;
        for (const Set& e : ends) {
            if constexpr (std::is_same_v<Set, PartSet>) out.push_back(e);
            else out.push_back(to_part_set(e));
        }
        return out;
    }

    const Feasibility& feasibility_;
    Mode mode_;
    const GraphSettings& settings_;
    const SplitGraph<Set>& graph_;
    Algorithm algorithm_;
    std::size_t threads_;
    Set root_{};
    Nodes nodes_;
    Interleavings<Numbers> interleavings_;
    std::chrono::steady_clock::time_point started_;
    std::vector<std::unique_ptr<Worker>> workers_;
    std::atomic<std::size_t> limited_nodes_{0};  // with a node limit: every node claimed, exactly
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
    if (n <= 64) return count_with<Word, WordShards>(feasibility, mode, threads, n == 64 ? ~Word{0} : (Word{1} << n) - 1);
    if (n <= 256) return count_with<Bits4, Bits4Shards>(feasibility, mode, threads, to_bits<4>(PartSet::first(n)));
    return count_with<PartSet, PartSetShards>(feasibility, mode, threads, PartSet::first(n));
}

}  // namespace aoplan::detail
