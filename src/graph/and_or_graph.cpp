#include "aoplan/graph/and_or_graph.hpp"

#include <limits>
#include <stdexcept>

#include <fmt/format.h>

namespace aoplan {

AndOrGraph::AndOrGraph(const Feasibility& feasibility, Mode mode, std::optional<Pieces> pieces,
                       std::optional<PartSet> root)
    : feasibility_(&feasibility),
      mode_(mode),
      pieces_(pieces ? std::move(*pieces) : Pieces::singletons(feasibility.part_count())),
      splitter_(std::in_place, feasibility, pieces_, feasibility.graph_settings().generator),
      settings_(&feasibility.graph_settings()),
      started_(std::chrono::steady_clock::now()),
      next_progress_(started_ + std::chrono::seconds(1)) {
    intern(root ? *root : PartSet::first(feasibility.part_count()));
}

std::size_t AndOrGraph::slot_of(const PartSet& s, std::size_t hash) const {
    const std::size_t mask = index_.size() - 1;
    const auto tag = static_cast<std::uint32_t>(hash >> 32);
    for (std::size_t k = hash & mask;; k = (k + 1) & mask) {
        const NodeId n = index_[k];
        if (n == free_slot || (tags_[k] == tag && nodes_[n].parts == s)) return k;
    }
}

void AndOrGraph::grow_index() {
    const std::size_t size = index_.empty() ? 64 : 2 * index_.size();
    index_.assign(size, free_slot);
    tags_.assign(size, 0);
    for (NodeId n = 0; n < nodes_.size(); ++n) {
        const std::size_t h = nodes_[n].parts.hash();
        const std::size_t k = slot_of(nodes_[n].parts, h);
        index_[k] = n;
        tags_[k] = static_cast<std::uint32_t>(h >> 32);
    }
}

std::optional<NodeId> AndOrGraph::find(const PartSet& s) const {
    if (index_.empty()) return std::nullopt;
    const NodeId n = index_[slot_of(s, s.hash())];
    if (n == free_slot) return std::nullopt;
    return n;
}

void AndOrGraph::stop(LimitExceeded::Kind kind, const std::string& why) const {
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started_).count();
    throw LimitExceeded(kind,
                        fmt::format("{} after {} nodes and {} hyperarcs in {:.1f} s", why, nodes_.size(), arcs_.size(), seconds),
                        nodes_.size(), arcs_.size(), seconds);
}

NodeId AndOrGraph::intern(const PartSet& s) {
    if (2 * (nodes_.size() + 1) > index_.size()) grow_index();  // at most half full
    const std::size_t h = s.hash();
    const std::size_t k = slot_of(s, h);
    if (index_[k] != free_slot) return index_[k];
    if (nodes_.size() >= std::numeric_limits<NodeId>::max())
        stop(LimitExceeded::Kind::memory, "the graph has more nodes than a 32-bit node id can name");
    if (settings_->max_nodes != 0 && nodes_.size() >= settings_->max_nodes)
        stop(LimitExceeded::Kind::nodes, fmt::format("the node limit ({}) was reached", settings_->max_nodes));
    const auto n = static_cast<NodeId>(nodes_.size());
    nodes_.push_back({s, false, {}});
    index_[k] = n;
    tags_[k] = static_cast<std::uint32_t>(h >> 32);
    return n;
}

void AndOrGraph::poll() {
    if (settings_->stop.interrupted()) stop(LimitExceeded::Kind::interrupted, "interrupted");
    if (settings_->stop.out_of_time()) stop(LimitExceeded::Kind::time, "the time limit was reached");
    if (settings_->memory_limit != 0 &&
        nodes_.size() * graph_node_bytes + arcs_.size() * graph_hyperarc_bytes > settings_->memory_limit)
        stop(LimitExceeded::Kind::memory, fmt::format("the memory limit ({} MB) was reached", settings_->memory_limit >> 20));
    if (settings_->progress) {
        const auto now = std::chrono::steady_clock::now();
        if (now >= next_progress_) {
            next_progress_ = now + std::chrono::milliseconds(250);
            settings_->progress({nodes_.size(), arcs_.size(), std::chrono::duration<double>(now - started_).count(), {}});
        }
    }
}

ArcRange AndOrGraph::hyperarcs(NodeId n) {
    if (nodes_[n].expanded) return nodes_[n].arcs;
    poll();
    const PartSet s = nodes_[n].parts;  // copy: interning children may move the node table
    const std::size_t begin = arcs_.size();
    try {
        splitter_->for_each_task(s, mode_, [&](const PartSet& first, const PartSet& second) {
            if ((++polls_ & 0xFFFF) == 0) poll();
            const NodeId a = intern(first);
            const NodeId b = intern(second);
            arcs_.push_back({n, a, b});
        });
    } catch (...) {
        arcs_.resize(begin);  // the node stays unexpanded
        throw;
    }
    nodes_[n].expanded = true;
    nodes_[n].arcs = {begin, arcs_.size()};
    return nodes_[n].arcs;
}

void AndOrGraph::narrow(const Feasibility& now, const RuledOut& ruled_out, std::vector<std::size_t>* kept_from) {
    if (now.part_count() != feasibility_->part_count())
        throw std::invalid_argument("AndOrGraph::narrow: the feasibility is of another product");
    // Each expanded node's hyperarcs lie together, nodes one after another: one pass over the
    // nodes' ranges moves the kept ones down and gives each node its new range. A node whose
    // hyperarcs none are ruled out (most) moves as a block, asking nothing of each.
    for (Node& node : nodes_)
        if (node.expanded && node.arcs.begin == node.arcs.end) node.arcs = {0, 0};
    std::size_t kept = 0;
    if (kept_from) {
        kept_from->clear();
        kept_from->reserve(arcs_.size());
    }
    for (std::size_t k = 0; k < arcs_.size();) {
        Node& node = nodes_[arcs_[k].parent];
        const std::size_t end = node.arcs.end;  // its range before
        const std::size_t begin = kept;
        if (!ruled_out.node(node.parts)) {
            if (kept_from)
                for (std::size_t a = k; a < end; ++a) kept_from->push_back(a);
            if (kept != k) std::copy(arcs_.begin() + static_cast<std::ptrdiff_t>(k), arcs_.begin() + static_cast<std::ptrdiff_t>(end),
                                     arcs_.begin() + static_cast<std::ptrdiff_t>(kept));
            kept += end - k;
        } else {
            for (std::size_t a = k; a < end; ++a) {
                const Hyperarc h = arcs_[a];
                if (ruled_out.task(nodes_[h.first].parts, nodes_[h.second].parts)) continue;
                if (kept_from) kept_from->push_back(a);
                arcs_[kept++] = h;
            }
        }
        node.arcs = {begin, kept};
        k = end;
    }
    arcs_.resize(kept);
    feasibility_ = &now;
    settings_ = &now.graph_settings();
    const SplitGenerator generator = splitter_->generator();
    splitter_.emplace(now, pieces_, generator);
}

void AndOrGraph::expand_all() {
    // Nodes are appended as they are discovered, so one pass over the growing table reaches
    // everything.
    for (NodeId n = 0; n < nodes_.size(); ++n) hyperarcs(n);
}

}  // namespace aoplan
