#include "aoplan/and_or_graph.hpp"

#include <limits>
#include <stdexcept>

namespace aoplan {

AndOrGraph::AndOrGraph(const Feasibility& feasibility, Mode mode, std::optional<Pieces> pieces,
                       std::optional<PartSet> root)
    : feasibility_(feasibility),
      mode_(mode),
      pieces_(pieces ? std::move(*pieces) : Pieces::singletons(feasibility.part_count())),
      splitter_(feasibility_, pieces_) {
    intern(root ? *root : PartSet::first(feasibility.part_count()));
}

std::optional<NodeId> AndOrGraph::find(const PartSet& s) const {
    auto it = index_.find(s);
    if (it == index_.end()) return std::nullopt;
    return it->second;
}

NodeId AndOrGraph::intern(const PartSet& s) {
    auto [it, inserted] = index_.emplace(s, static_cast<NodeId>(nodes_.size()));
    if (inserted) {
        if (nodes_.size() >= std::numeric_limits<NodeId>::max()) throw std::length_error("AND/OR graph too large");
        nodes_.push_back({s, false, {}});
    }
    return it->second;
}

ArcRange AndOrGraph::hyperarcs(NodeId n) {
    if (nodes_[n].expanded) return nodes_[n].arcs;
    const PartSet s = nodes_[n].parts;  // copy: interning children may move the node table
    const std::size_t begin = arcs_.size();
    for (const Split& split : splitter_.admissible_splits(s)) {
        if (!feasibility_.is_task(split.first, split.second, mode_)) continue;
        const NodeId a = intern(split.first);
        const NodeId b = intern(split.second);
        arcs_.push_back({n, a, b});
    }
    nodes_[n].expanded = true;
    nodes_[n].arcs = {begin, arcs_.size()};
    return nodes_[n].arcs;
}

void AndOrGraph::expand_all() {
    // Nodes are appended as they are discovered, so one pass over the growing table reaches
    // everything.
    for (NodeId n = 0; n < nodes_.size(); ++n) hyperarcs(n);
}

}  // namespace aoplan
