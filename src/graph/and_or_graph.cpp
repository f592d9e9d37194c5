#include "aoplan/graph/and_or_graph.hpp"

#include <algorithm>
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
    nodes_.push_back({s, false, 0, {}});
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
    if (nodes_[n].expanded) {
        if (nodes_[n].narrowed != narrowings_.size()) narrow_node(nodes_[n]);
        return nodes_[n].arcs;
    }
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
    nodes_[n].narrowed = static_cast<std::uint32_t>(narrowings_.size());  // expanded under the latest
    nodes_[n].arcs = {begin, arcs_.size()};
    return nodes_[n].arcs;
}

void AndOrGraph::narrow(const Feasibility& now, RuledOut ruled_out) {
    if (now.part_count() != feasibility_->part_count())
        throw std::invalid_argument("AndOrGraph::narrow: the feasibility is of another product");
    if (narrowings_.size() >= std::numeric_limits<std::uint32_t>::max())
        throw std::length_error("AndOrGraph::narrow: too many narrowings");
    narrowings_.reserve(narrowings_.size() + 1);
    const SplitGenerator generator = splitter_->generator();
    splitter_.emplace(now, pieces_, generator);
    narrowings_.push_back(std::move(ruled_out));
    feasibility_ = &now;
    settings_ = &now.graph_settings();
}

// The node's hyperarcs that a narrowing since its last rules out are dropped, the others moved
// down in their order. Whether each stays is worked out before anything moves, so that a
// throwing test leaves the node as it was.
void AndOrGraph::narrow_node(Node& node) {
    parted_.clear();
    asking_.clear();
    for (std::size_t k = node.narrowed; k < narrowings_.size(); ++k) {
        const RuledOut& r = narrowings_[k];
        for (const PartSet& parts : r.parted)
            if (parts.common(node.parts) >= 2) parted_.push_back(&parts);
        if (r.task && (!r.node || r.node(node.parts))) asking_.push_back(&r);
    }
    if (!parted_.empty() || !asking_.empty()) {
        const ArcRange arcs = node.arcs;
        kept_.assign(arcs.end - arcs.begin, 1);
        for (std::size_t a = arcs.begin; a < arcs.end; ++a) {
            const PartSet& first = nodes_[arcs_[a].first].parts;
            const PartSet& second = nodes_[arcs_[a].second].parts;
            bool out = false;
            for (const PartSet* parts : parted_) out = out || (parts->intersects(first) && parts->intersects(second));
            for (const RuledOut* r : asking_) out = out || r->task(*feasibility_, first, second);
            kept_[a - arcs.begin] = out ? 0 : 1;
        }
        // Runs of hyperarcs kept move down together.
        std::size_t to = arcs.begin;
        for (std::size_t a = arcs.begin; a < arcs.end;) {
            if (!kept_[a - arcs.begin]) {
                ++a;
                continue;
            }
            std::size_t run = a + 1;
            while (run < arcs.end && kept_[run - arcs.begin]) ++run;
            if (to != a) {
                std::copy(arcs_.begin() + static_cast<std::ptrdiff_t>(a), arcs_.begin() + static_cast<std::ptrdiff_t>(run),
                          arcs_.begin() + static_cast<std::ptrdiff_t>(to));
                if (moved_) moved_(a, to, run - a);
            }
            to += run - a;
            a = run;
        }
        node.arcs.end = to;
    }
    node.narrowed = static_cast<std::uint32_t>(narrowings_.size());
}

void AndOrGraph::expand_all() {
    // Nodes are appended as they are discovered, so one pass over the growing table reaches
    // everything.
    for (NodeId n = 0; n < nodes_.size(); ++n) hyperarcs(n);
}

}  // namespace aoplan
