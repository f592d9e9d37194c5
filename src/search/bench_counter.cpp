#include <algorithm>
#include <array>
#include <bit>
#include <chrono>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "aoplan/errors.hpp"
#include "aoplan/search/graph_counter.hpp"
#include "search/counting.hpp"

namespace aoplan {

using detail::Wide;
using detail::Word;

// The tasks of a set of parts depend on the set alone, not on the bench it lies on: the benches
// of one repair share the task lists of their nodes, found once at the level of parts (the split
// generator and TaskTest of the depth-first pass) and kept. A bench's tasks of a node are then
// the node's tasks whose halves are unions of the bench's pieces: each a test of a few words,
// with no split generated, no task tested and no set hashed. The nodes of a bench are found from
// the whole product down, keeping their tasks, and counted from the pieces up in unchecked
// arithmetic, 64 or 128 bits by what each node's number of pieces allows (with at most
// max_pieces pieces no count exceeds 128 bits).
//
// A node whose parts have too many splits (a large piece that is not one part, on a dense
// product: the splits cut it every way), or a table grown past its budget, is left to
// count_pieces_graph: the bench that needs it is counted there.
struct BenchCounter::Pass {
    // Splits one node may give at the level of parts.
    static constexpr std::size_t max_node_splits = 4096;

    Pass(const Feasibility& f, Mode mode)
        : f(f),
          max_bytes(kept_budget(f.graph_settings())),
          graph(detail::split_graph<Word>(f)),
          test(f, mode),
          algorithm(detail::algorithm_of(f.graph_settings().generator)),
          whole(f.part_count() == 64 ? ~Word{0} : (Word{1} << f.part_count()) - 1) {
        piece_parts.assign(65, 0);  // [64]: nothing, for an empty edge (the whole product in two)
        for (std::size_t a = 0; a <= max_pieces; ++a)
            for (std::size_t b = 0; a + b <= max_pieces; ++b)
                interleavings[a + b][a] = static_cast<std::uint64_t>(detail::WideNumbers::binomial(a + b, a));
        root = intern(whole);
    }

    // The counts, or nothing when a node is refused.
    std::optional<GraphCounts> run(const std::vector<PartSet>& pieces) {
        started = std::chrono::steady_clock::now();
        if (++bench == 0) {  // the stamps wrapped around: none may look current
            for (Kept& k : kept) k.stamp = 0;
            bench = 1;
        }
        leaders = 0;
        for (const PartSet& p : pieces) {
            const Word w = detail::to_word(p);
            leaders |= w & (~w + 1);
            for (Word b = w; b != 0; b &= b - 1) piece_parts[static_cast<std::size_t>(std::countr_zero(b))] = w;
        }
        std::optional<GraphCounts> out;
        if (find_nodes()) {
            count_nodes();
            out = GraphCounts{found.size(), tasks.size(), detail::WideNumbers::to_count(trees[0]),
                              detail::WideNumbers::to_count(sequences[0]), {}};
        }
        found.clear();
        found_parts.clear();
        tasks.clear();
        return out;
    }

    // Of the kept sets and tasks (the hash table half full).
    [[nodiscard]] std::size_t bytes() const {
        return kept.size() * (sizeof(Kept) + 2 * (sizeof(Word) + sizeof(std::uint32_t))) + arcs.size() * arc_bytes;
    }

private:
    // A set of parts kept across benches: its tasks (once expanded), and the current bench's
    // number for it (when stamp is the bench's). One cache line holds all a bench reads of it.
    // Its tasks are arcs[begin, begin + few + many): first those whose edge (below) is one or
    // two parts, then the others.
    struct Kept {
        static constexpr std::uint32_t unexpanded = std::numeric_limits<std::uint32_t>::max();
        static constexpr std::uint32_t refused = unexpanded - 1;
        std::uint32_t stamp = 0;
        std::uint32_t index = 0;
        std::uint32_t begin = unexpanded;
        std::uint16_t few = 0, many = 0;
    };
    // A task of a kept node: its halves, and what tells whether it keeps to a bench's pieces:
    // one half's parts that touch the other half (its edge: of the half whose edge is smaller)
    // and the other half's parts (`far`). A piece in both halves holds a contact between them
    // (pieces are connected), so it holds a part of the edge. The edge is edges[arc], and for
    // the tasks whose edge is one or two parts also the indices of those, touch[arc] (64 for
    // none: the whole product in two).
    struct Arc {
        Word far = 0;
        std::uint32_t near_half = 0, far_half = 0;
    };

    [[nodiscard]] std::size_t pieces_in(Word parts) const { return static_cast<std::size_t>(std::popcount(parts & leaders)); }

    // The bench's nodes from the whole product down (in the order found) with their tasks.
    bool find_nodes() {
        local(root, whole);
        task_start.assign(1, 0);
        for (std::size_t k = 0; k < found.size(); ++k) {
            const std::uint32_t id = found[k];
            const Word s = found_parts[k];
            if (pieces_in(s) > 1) {
                if (kept[id].begin == Kept::unexpanded) expand(id, s);
                if (kept[id].begin == Kept::refused) return false;
                // The arcs that keep to the pieces first, without a branch (about half of them
                // do, at random), then their halves.
                const Kept& node = kept[id];
                keeping.resize(std::size_t{node.few} + node.many);
                std::size_t n = 0;
                for (std::uint32_t a = node.begin, end = a + node.few; a < end; ++a) {
                    keeping[n] = a;
                    n += ((piece_parts[touch[a][0]] | piece_parts[touch[a][1]]) & arcs[a].far) == 0 ? 1 : 0;
                }
                for (std::uint32_t a = node.begin + node.few, end = a + node.many; a < end; ++a) {
                    Word reach = 0;
                    for (Word e = edges[a]; e != 0; e &= e - 1) reach |= piece_parts[static_cast<std::size_t>(std::countr_zero(e))];
                    keeping[n] = a;
                    n += (reach & arcs[a].far) == 0 ? 1 : 0;
                }
                for (std::size_t j = 0; j < n; ++j) {
                    const Arc& arc = arcs[keeping[j]];
                    const std::uint32_t near = local(arc.near_half, s ^ arc.far);
                    tasks.emplace_back(near, local(arc.far_half, arc.far));
                }
                if ((++polls & 0xFF) == 0) poll();
            }
            task_start.push_back(static_cast<std::uint32_t>(tasks.size()));
        }
        return true;
    }
    // The bench's number for a kept node, numbering it when first met.
    std::uint32_t local(std::uint32_t id, Word parts) {
        Kept& k = kept[id];
        if (k.stamp == bench) return k.index;
        const GraphSettings& settings = f.graph_settings();
        if (settings.max_nodes != 0 && found.size() >= settings.max_nodes)
            stop(LimitExceeded::Kind::nodes, fmt::format("the node limit ({}) was reached", settings.max_nodes));
        k.stamp = bench;
        k.index = static_cast<std::uint32_t>(found.size());
        found.push_back(id);
        found_parts.push_back(parts);
        return k.index;
    }

    // Children have fewer pieces than their parents: by the number of pieces, from one up. A
    // node of k pieces has at most as many trees and sequences as the complete product of k
    // parts, (2k - 3)!! and k! (k - 1)! / 2^(k - 1): its sums are done in 64 bits where those
    // fit (trees up to 18 pieces, sequences up to 15; the children's counts then fit too, and
    // are read as such), in 128 bits above.
    void count_nodes() {
        const std::size_t n = found.size();
        order.resize(n);
        std::array<std::uint32_t, max_pieces + 2> start{};
        sizes.resize(n);
        for (std::size_t k = 0; k < n; ++k) {
            sizes[k] = static_cast<std::uint8_t>(pieces_in(found_parts[k]));
            ++start[sizes[k] + std::size_t{1}];
        }
        for (std::size_t c = 1; c < start.size(); ++c) start[c] += start[c - 1];
        for (std::uint32_t k = 0; k < n; ++k) order[start[sizes[k]]++] = k;
        trees.resize(n);
        sequences.resize(n);
        for (const std::uint32_t k : order) {
            const std::size_t size = sizes[k];
            if (size == 1) {
                trees[k] = 1;
                sequences[k] = 1;
            } else if (size <= 15) {
                sum<std::uint64_t, std::uint64_t>(k, size);
            } else if (size <= 18) {
                sum<std::uint64_t, Wide>(k, size);
            } else {
                sum<Wide, Wide>(k, size);
            }
        }
    }
    template <class T, class Q>
    void sum(std::uint32_t k, std::size_t size) {
        const std::uint64_t* ways = interleavings[size - 2].data();  // C(size - 2, tasks of the first half)
        T t = 0;
        Q q = 0;
        for (std::uint32_t j = task_start[k]; j < task_start[k + 1]; ++j) {
            const auto [a, b] = tasks[j];
            t += static_cast<T>(trees[a]) * static_cast<T>(trees[b]);
            q += static_cast<Q>(sequences[a]) * static_cast<Q>(sequences[b]) * ways[sizes[a] - 1];
        }
        trees[k] = t;
        sequences[k] = q;
    }

    // A kept node's tasks at the level of parts (every bench that meets the node filters them).
    void expand(std::uint32_t id, Word s) {
        const std::size_t arcs_before = arcs.size();
        std::size_t splits = 0;
        struct Refused {};
        found_arcs.clear();
        auto emit = [&](const Word& a, const Word& b) {
            if (++splits > max_node_splits) throw Refused{};
            if (!test(a, b)) return;
            const Word edge_a = a & graph.reach(b), edge_b = b & graph.reach(a);
            const bool from_a = std::popcount(edge_a) <= std::popcount(edge_b);
            const std::uint32_t ia = intern(a), ib = intern(b);
            found_arcs.push_back(from_a ? Found{{b, ia, ib}, edge_a} : Found{{a, ib, ia}, edge_b});
            // Held to the budget as the halves are kept, so a refused node passes it by one task.
            if (bytes() + found_arcs.size() * arc_bytes > max_bytes) throw Refused{};
        };
        try {
            detail::splits(graph, algorithm, s, emit, s != whole);  // below the whole product, halves of splits
        } catch (const Refused&) {
            kept[id].begin = Kept::refused;
            return;
        }
        const auto few = std::stable_partition(found_arcs.begin(), found_arcs.end(), [](const Found& f) { return std::popcount(f.edge) <= 2; });
        for (const Found& f : found_arcs) {
            arcs.push_back(f.arc);
            edges.push_back(f.edge);
            const auto first = static_cast<std::uint8_t>(f.edge == 0 ? 64 : std::countr_zero(f.edge));
            const auto last = static_cast<std::uint8_t>(f.edge == 0 ? 64 : 63 - std::countl_zero(f.edge));
            touch.push_back({first, last});
        }
        kept[id].begin = static_cast<std::uint32_t>(arcs_before);
        kept[id].few = static_cast<std::uint16_t>(few - found_arcs.begin());
        kept[id].many = static_cast<std::uint16_t>(found_arcs.end() - few);
    }

    std::uint32_t intern(Word s) {
        const auto [id, inserted] = table.insert(s, static_cast<std::uint32_t>(kept.size()));
        if (inserted) kept.emplace_back();
        return id;
    }

    void poll() {
        const GraphSettings& settings = f.graph_settings();
        if (settings.stop.interrupted()) stop(LimitExceeded::Kind::interrupted, "interrupted");
        if (settings.stop.out_of_time()) stop(LimitExceeded::Kind::time, "the time limit was reached");
        if (settings.memory_limit != 0 && found.size() * counted_node_bytes > settings.memory_limit)
            stop(LimitExceeded::Kind::memory, fmt::format("the memory limit ({} MB) was reached", settings.memory_limit >> 20));
    }
    [[noreturn]] void stop(LimitExceeded::Kind kind, const std::string& why) {
        const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        const std::size_t nodes_found = found.size(), arcs_found = tasks.size();
        found.clear();
        found_parts.clear();
        tasks.clear();
        throw LimitExceeded(kind, fmt::format("{} after {} nodes and {} hyperarcs in {:.1f} s", why, nodes_found, arcs_found, seconds),
                            nodes_found, arcs_found, seconds);
    }

    const Feasibility& f;
    const std::size_t max_bytes;  // of the kept nodes and tasks
    detail::SplitGraph<Word> graph;
    detail::TaskTest<Word> test;
    detail::Algorithm algorithm;
    Word whole;
    std::array<std::array<std::uint64_t, max_pieces + 1>, max_pieces + 1> interleavings{};  // [n][k]: C(n, k)
    // Kept across benches: the sets of parts met, by id, with their tasks.
    detail::HashTable table;
    std::vector<Kept> kept;
    std::vector<Arc> arcs;
    std::vector<Word> edges;                         // [arc]
    std::vector<std::array<std::uint8_t, 2>> touch;  // [arc]
    static constexpr std::size_t arc_bytes = sizeof(Arc) + sizeof(Word) + 2;
    struct Found {
        Arc arc;
        Word edge;
    };
    std::vector<Found> found_arcs;  // of the node being expanded
    static_assert(max_node_splits <= std::numeric_limits<std::uint16_t>::max(), "Kept counts its tasks in 16 bits");
    std::uint32_t root = 0;
    // The bench's: its pieces, its nodes and their tasks.
    std::vector<Word> piece_parts;  // [part]: the parts of its piece
    Word leaders = 0;               // the lowest part of each piece
    std::uint32_t bench = 0;
    std::vector<std::uint32_t> found;       // [bench node]: the kept node
    std::vector<Word> found_parts;          // [bench node]: its parts
    std::vector<std::uint32_t> task_start;  // [bench node], [bench node + 1]: its tasks
    std::vector<std::pair<std::uint32_t, std::uint32_t>> tasks;
    std::vector<std::uint32_t> keeping;  // a node's arcs that keep to the pieces
    std::vector<std::uint8_t> sizes;     // [bench node]: its pieces
    std::vector<std::uint32_t> order;
    std::vector<Wide> trees, sequences;  // [bench node]
    std::size_t polls = 0;
    std::chrono::steady_clock::time_point started;
};

std::size_t BenchCounter::kept_budget(const GraphSettings& settings) {
    constexpr std::size_t most = std::size_t{64} << 20;
    if (settings.memory_limit == 0) return most;
    // One counter a thread; the benches' own nodes and the graphs of the repair take the rest.
    return std::min(most, settings.memory_limit / (2 * std::max<std::size_t>(settings.threads, 1)));
}

std::size_t BenchCounter::kept_bytes() const { return pass_ ? pass_->bytes() : 0; }

BenchCounter::BenchCounter(const Feasibility& feasibility, Mode mode) : feasibility_(feasibility), mode_(mode) {
    if (feasibility.part_count() >= 2 && feasibility.part_count() <= 64) pass_ = std::make_unique<Pass>(feasibility, mode);
}

BenchCounter::~BenchCounter() = default;

GraphCounts BenchCounter::count(const Pieces& pieces) {
    for (const PartSet& p : pieces.all())
        if (p.size() > 1 && !feasibility_.connected(p)) throw std::invalid_argument("BenchCounter: a piece is not connected");
    if (pieces.all().size() == 1) return {1, 0, 1, 1, {}};
    if (pass_ && pieces.all().size() <= max_pieces)
        if (auto counted = pass_->run(pieces.all())) return *std::move(counted);
    GraphCounts c = count_pieces_graph(feasibility_, mode_, pieces);
    c.dead_ends.clear();
    return c;
}

}  // namespace aoplan
