#pragma once
// What `aoplan count` prints, without materialising the graph (DESIGN §7): a pass that visits
// each node's splits once and keeps per node only its two counts (trees and sequences: for full
// plans every tree of a node has |node| - 1 tasks, so sequences are one term). Up to 20 parts,
// the dense pass (src/search/dense_counter.cpp): every subset a slot of an index, the nodes
// found from the whole product down and counted from the single parts up, their tasks kept in
// between (8 bytes each, up to 256 MB). Beyond, a depth-first pass from the whole product that
// never stores a hyperarc. Counts are exact: 128-bit integers while they fit, GMP beyond (the
// pass is then run again with GMP; up to 20 parts no count can go past 128 bits).
//
// The split generator, the threads and the limits come from feasibility.graph_settings(); a
// limit throws LimitExceeded. The counts do not depend on the number of threads. Before the pass, when a memory limit is set, the whole product's tasks are
// counted (up to what the memory would allow): a product whose graph cannot fit is refused
// with an estimate instead of running out of memory (the complete product of 30 parts).

#include <cstddef>
#include <memory>
#include <vector>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/feasibility/pieces.hpp"
#include "aoplan/search/plan_counts.hpp"

namespace aoplan {

struct GraphCounts {
    std::size_t nodes = 0;
    std::size_t hyperarcs = 0;
    Count trees;
    Count sequences;
    // When there is no tree: subassemblies of more than one piece with no feasible task (where
    // the ways through the graph end), each the nearest to the whole product along one of its
    // tasks (every task of the way there has no tree either), nearest first, distinct, at
    // most max_dead_ends. Found by the counting pass itself (search/diagnosis.hpp explains them).
    static constexpr std::size_t max_dead_ends = 8;
    std::vector<PartSet> dead_ends;
};

// Nodes and hyperarcs of the full graph of the whole product in `mode`, and the trees and
// sequences of its full plans (goal nodes: single parts), as AndOrGraph, SearchSpace and
// TreeCounter would give them.
[[nodiscard]] GraphCounts count_full_graph(const Feasibility& feasibility, Mode mode);

// The same over the pieces of a bench (connected subassemblies that partition the product,
// else std::invalid_argument): nodes are unions of pieces, goals the pieces themselves, and
// every tree of a node of k pieces has k - 1 tasks. What AndOrGraph, PieceGoals and
// TreeCounter would give for the reassembly of those pieces (one thread, no memory estimate, no
// progress reports: it may be called on several threads at once, as ReplacePart::count does).
[[nodiscard]] GraphCounts count_pieces_graph(const Feasibility& feasibility, Mode mode, const Pieces& pieces);

// count_pieces_graph for many benches of one product, one after another (one thread's: keep one
// per thread). The tasks of a set of parts are the same on every bench: the counter keeps each
// set it meets with its tasks at the level of parts, and a bench's tasks of a node are those
// whose halves keep to its pieces; the nodes are found from the whole product down and counted
// from the pieces up (src/search/bench_counter.cpp). The same counts, nodes and hyperarcs as
// count_pieces_graph, which it falls back to for a bench of more than max_pieces pieces, a
// product of more than 64 parts, or a node with too many splits to keep. No dead ends are
// looked for: `dead_ends` is always empty. The limits of the settings apply to each bench, as
// there; the kept sets and tasks stay within kept_budget (a node that would pass it is left to
// count_pieces_graph, as one with too many splits is).
class BenchCounter {
public:
    // Up to 23 pieces no count of trees or sequences exceeds 128 bits: the complete product of
    // 23 pieces has 23! 22! / 2^22 sequences, under 2^123.
    static constexpr std::size_t max_pieces = 23;

    BenchCounter(const Feasibility& feasibility, Mode mode);
    ~BenchCounter();
    BenchCounter(const BenchCounter&) = delete;
    BenchCounter& operator=(const BenchCounter&) = delete;

    [[nodiscard]] GraphCounts count(const Pieces& pieces);

    // Bytes the kept sets and tasks of one counter may take: 64 MB, or with a memory limit set
    // at most half of it shared by the settings' threads (one counter each).
    [[nodiscard]] static std::size_t kept_budget(const GraphSettings& settings);
    // Bytes they take now (the estimate that is held to the budget).
    [[nodiscard]] std::size_t kept_bytes() const;

private:
    struct Pass;
    const Feasibility& feasibility_;
    Mode mode_;
    std::unique_ptr<Pass> pass_;  // null beyond 64 parts
};

// Bytes per node of the counting pass, for estimates (AndOrGraph's own: and_or_graph.hpp).
inline constexpr std::size_t counted_node_bytes = 64;     // count_full_graph

// A lower bound on the size of the full graph: the whole product's tasks, counted up to `cap`.
struct SizeEstimate {
    std::size_t root_tasks = 0;  // counted, at most cap
    bool capped = false;         // there are more
    [[nodiscard]] std::size_t nodes_at_least() const { return 1 + 2 * root_tasks; }
};
[[nodiscard]] SizeEstimate estimate_full_graph(const Feasibility& feasibility, Mode mode, std::size_t cap);

// The number k of parts that can each come off alone whatever else has come off: leaves of a
// spanning tree of the contacts, fastened to nothing, not the fixture, each free of every other
// part along some direction, in a model without gravity, unstable sets or task annotations.
// Every set of them can be removed, so the full graph has at least 2^k nodes. 0 when the
// rules do not allow the argument.
[[nodiscard]] std::size_t loose_parts(const Feasibility& feasibility);

// Throws LimitExceeded (memory) when the graph cannot fit the settings' memory limit at
// `node_bytes` per node and `arc_bytes` per hyperarc; does nothing without a memory limit.
void check_memory_estimate(const Feasibility& feasibility, Mode mode, std::size_t node_bytes, std::size_t arc_bytes);

}  // namespace aoplan
