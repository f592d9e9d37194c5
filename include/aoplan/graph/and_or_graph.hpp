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
    // must outlive the graph. Node ids do not change.
    //
    // Lazily: an expanded node is narrowed when its hyperarcs are next asked for, by every
    // narrowing since its last, so that a search after an event pays only for the nodes it
    // looks at, not for the whole graph kept. So `ruled_out` is kept with the graph: `node` is
    // asked once of each expanded node (false: none of its hyperarcs is ruled out, and `task` is
    // not asked of them: most nodes hold no two parts of an attachment an event seized), and
    // `task` is given the graph's feasibility at the time it is asked (that of the latest
    // narrowing, which rules out at least what `now` does), not `now`, which may be gone.
    // `parted` says the commonest case without a call per hyperarc: a hyperarc whose two halves
    // both meet one of its sets is ruled out (an attachment that stops under `now`: its parts
    // may no longer be parted), and only a node that holds two parts of one can lose one that way.
    // `task` may be empty (nothing more is ruled out); without `node`, every node asks it.
    // Narrowing a node moves its hyperarcs kept down within its range, so a hyperarc's index
    // changes when its node is narrowed and only then; `moved`, when given (set_moved), is told
    // each move. hyperarc(k) of an index in no node's range, as hyperarcs() gives it now, is a
    // hyperarc ruled out: walk a narrowed graph by node, not by index.
    struct RuledOut {
        std::vector<PartSet> parted;
        std::function<bool(const PartSet& node)> node;
        std::function<bool(const Feasibility& now, const PartSet& first, const PartSet& second)> task;
    };
    void narrow(const Feasibility& now, RuledOut ruled_out);
    // What keeps data by hyperarc index beside the graph is told that narrowing moved the
    // `count` hyperarcs from index `from` on to `to` on (always lower, within their node's
    // range; the ranges may overlap, as for std::copy). It must not throw.
    using Moved = std::function<void(std::size_t from, std::size_t to, std::size_t count)>;
    void set_moved(Moved moved) { moved_ = std::move(moved); }

    // Expands everything reachable from the root (on the calling thread: see
    // docs/ARCHITECTURE.md, "Threads").
    void expand_all();

    // What has been built so far (everything after expand_all). hyperarc_count() is one past
    // the largest hyperarc index (after narrow(), the ruled-out hyperarcs' indices are below it
    // too).
    [[nodiscard]] std::size_t node_count() const { return nodes_.size(); }
    [[nodiscard]] std::size_t hyperarc_count() const { return arcs_.size(); }

private:
    struct Node {
        PartSet parts;
        bool expanded = false;
        std::uint32_t narrowed = 0;  // expanded: by the first `narrowed` of narrowings_
        ArcRange arcs;
    };
    NodeId intern(const PartSet& s);
    void narrow_node(Node& node);  // by the narrowings since its last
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
    std::vector<RuledOut> narrowings_;  // every narrow() so far, in order
    // narrow_node's: the sets of `parted` the node holds two parts of, the narrowings whose `task`
    // it asks, and per hyperarc of the node whether it stays.
    std::vector<const PartSet*> parted_;
    std::vector<const RuledOut*> asking_;
    std::vector<std::uint8_t> kept_;
    Moved moved_;
    const GraphSettings* settings_;
    std::chrono::steady_clock::time_point started_;
    std::chrono::steady_clock::time_point next_progress_;
    std::size_t polls_ = 0;
};

}  // namespace aoplan
