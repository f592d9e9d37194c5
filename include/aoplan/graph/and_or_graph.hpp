#pragma once
// The AND/OR graph of a product in one mode (DESIGN §3): subassemblies as nodes, tasks as
// hyperarcs to the two halves. Built lazily from the root: a node's hyperarcs are computed the
// first time they are asked for, so a search that stops at goal nodes never pays for the
// rest of the graph.
//
// The split generator and the limits come from the feasibility's GraphSettings: past the node
// limit or the deadline, or when interrupted, hyperarcs() and expand_all() throw LimitExceeded.

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "aoplan/errors.hpp"
#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/feasibility/pieces.hpp"
#include "aoplan/graph/split_enumerator.hpp"

namespace aoplan {

using NodeId = std::uint32_t;

struct Hyperarc {
    NodeId parent;
    NodeId first;   // the half that holds the lowest part of the parent
    NodeId second;
};

// Indices into the graph's hyperarc list; stable while the graph grows.
struct ArcRange {
    std::size_t begin = 0;
    std::size_t end = 0;
};

// Bytes an AndOrGraph holds per node (node 56, index slots, growth) and per hyperarc, for the
// memory limit and the estimates made before a build (search/graph_counter.hpp).
inline constexpr std::size_t graph_node_bytes = 112;
inline constexpr std::size_t graph_hyperarc_bytes = 12;

class AndOrGraph {
public:
    // The graph of `root` (default: the whole product) in `mode`, never cutting a piece.
    AndOrGraph(const Feasibility& feasibility, Mode mode, std::optional<Pieces> pieces = std::nullopt,
               std::optional<PartSet> root = std::nullopt);
    AndOrGraph(const AndOrGraph&) = delete;
    AndOrGraph& operator=(const AndOrGraph&) = delete;

    [[nodiscard]] NodeId root() const { return 0; }
    [[nodiscard]] Mode mode() const { return mode_; }
    [[nodiscard]] const Feasibility& feasibility() const { return *feasibility_; }
    [[nodiscard]] const Model& model() const { return feasibility_->model(); }
    [[nodiscard]] const Pieces& pieces() const { return pieces_; }

    [[nodiscard]] const PartSet& parts(NodeId n) const { return nodes_[n].parts; }
    [[nodiscard]] std::optional<NodeId> find(const PartSet& s) const;
    // The node of a subassembly, added if new: a second entry point (replanning starts from the
    // pieces on the bench, not from the whole product).
    NodeId node(const PartSet& s) { return intern(s); }
    // Expands the node on first use.
    ArcRange hyperarcs(NodeId n);
    [[nodiscard]] const Hyperarc& hyperarc(std::size_t k) const { return arcs_[k]; }
    [[nodiscard]] bool expanded(NodeId n) const { return nodes_[n].expanded; }

    // Every split of the node into two admissible unions of pieces, tasks or not: what a
    // diagnosis looks at to say why a node has no task.
    [[nodiscard]] std::vector<Split> admissible_splits(NodeId n) const { return splitter_->admissible_splits(nodes_[n].parts); }

    // The graph of `now` without building it again, where `now` allows no task that the
    // graph's feasibility does not (what a repair's events do: attachments seized, tools lost,
    // tasks failed): every node built stays, each expanded node keeps its hyperarcs but those
    // `ruled_out` names, in their order, and nodes expand under `now` from here on. `ruled_out`
    // must name exactly the hyperarcs (by their halves) that are no tasks under `now`; `now`
    // must outlive the graph. Hyperarc indices change; node ids do not. `node` is asked once for
    // each expanded node: false says that none of its hyperarcs is ruled out, and `task` is not
    // asked of them (most nodes hold no two parts of an attachment an event seized).
    // `kept_from`, when given, is set to the index each hyperarc kept had before, in the new
    // order (for what callers keep by hyperarc index).
    struct RuledOut {
        std::function<bool(const PartSet& node)> node;
        std::function<bool(const PartSet& first, const PartSet& second)> task;
    };
    void narrow(const Feasibility& now, const RuledOut& ruled_out, std::vector<std::size_t>* kept_from = nullptr);

    // Expands everything reachable from the root (on the calling thread: see
    // docs/ARCHITECTURE.md, "Threads").
    void expand_all();

    // What has been built so far (everything after expand_all).
    [[nodiscard]] std::size_t node_count() const { return nodes_.size(); }
    [[nodiscard]] std::size_t hyperarc_count() const { return arcs_.size(); }

private:
    struct Node {
        PartSet parts;
        bool expanded = false;
        ArcRange arcs;
    };
    NodeId intern(const PartSet& s);
    // The slot of `s` in index_: the node there holds it, or the slot is free.
    [[nodiscard]] std::size_t slot_of(const PartSet& s, std::size_t hash) const;
    void grow_index();
    void poll();  // limits and progress, now and then
    [[noreturn]] void stop(LimitExceeded::Kind kind, const std::string& why) const;

    const Feasibility* feasibility_;
    Mode mode_;
    Pieces pieces_;
    std::optional<SplitEnumerator> splitter_;  // always set; optional to be made again by narrow()
    std::vector<Node> nodes_;
    std::vector<Hyperarc> arcs_;
    // Node ids by subassembly, open addressing with linear probing: the sets live in nodes_
    // only, and finding one costs no allocation (interning is most of building a graph).
    static constexpr NodeId free_slot = static_cast<NodeId>(-1);
    std::vector<NodeId> index_;
    std::vector<std::uint32_t> tags_;  // per slot, the high bits of the hash, compared first
    const GraphSettings* settings_;
    std::chrono::steady_clock::time_point started_;
    std::chrono::steady_clock::time_point next_progress_;
    std::size_t polls_ = 0;
};

}  // namespace aoplan
