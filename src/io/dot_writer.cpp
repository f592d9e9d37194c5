#include "aoplan/io/dot_writer.hpp"

#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

namespace aoplan {

Drawing drawing_of(const AndOrGraph& graph, std::string title) {
    Drawing d;
    d.title = std::move(title);
    for (NodeId n = 0; n < graph.node_count(); ++n) d.nodes.push_back(graph.parts(n));
    for (std::size_t k = 0; k < graph.hyperarc_count(); ++k) {
        const Hyperarc& h = graph.hyperarc(k);
        d.arcs.push_back({graph.parts(h.parent), graph.parts(h.first), graph.parts(h.second), 0});
    }
    return d;
}

void highlight(Drawing& drawing, const std::vector<TaskStep>& tasks, std::string label, std::string color) {
    const unsigned bit = 1u << drawing.trees.size();
    drawing.trees.push_back({std::move(label), std::move(color)});
    std::unordered_set<PartSet> nodes(drawing.nodes.begin(), drawing.nodes.end());
    auto add_node = [&](const PartSet& s) {
        if (nodes.insert(s).second) drawing.nodes.push_back(s);
    };
    for (const TaskStep& step : tasks) {
        const PartSet& moving = step.details.moving;
        const PartSet& fixed = step.details.fixed;
        add_node(step.node);
        add_node(moving);
        add_node(fixed);
        bool found = false;
        for (Drawing::Arc& a : drawing.arcs)
            if (a.parent == step.node && (a.first == moving || a.second == moving)) {
                a.trees |= bit;
                found = true;
            }
        if (!found) drawing.arcs.push_back({step.node, fixed, moving, bit});
    }
}

void write_dot(std::ostream& out, const Model& model, const Drawing& drawing) {
    auto quote = [](const std::string& s) { return nlohmann::json(s).dump(); };
    std::unordered_map<PartSet, std::size_t> id;
    out << "digraph aoplan {\n";
    out << "  graph [rankdir=TB, nodesep=0.25, ranksep=0.6, label=" << quote(drawing.title)
        << ", labelloc=t, fontname=\"Helvetica\"];\n";
    out << "  node [shape=box, style=\"rounded,filled\", fillcolor=white, fontname=\"Helvetica\"];\n";
    out << "  edge [arrowhead=none];\n";
    // Nodes with the same number of parts share a rank, as in the paper's figure.
    std::vector<std::vector<std::size_t>> ranks(model.part_count() + 1);
    for (std::size_t k = 0; k < drawing.nodes.size(); ++k) {
        id[drawing.nodes[k]] = k;
        ranks[drawing.nodes[k].size()].push_back(k);
        out << fmt::format("  n{} [label={}];\n", k, quote(model.label(drawing.nodes[k])));
    }
    for (std::size_t r = ranks.size(); r-- > 1;) {
        if (ranks[r].size() < 2) continue;
        out << "  { rank=same;";
        for (auto k : ranks[r]) out << " n" << k << ";";
        out << " }\n";
    }
    for (std::size_t k = 0; k < drawing.arcs.size(); ++k) {
        const Drawing::Arc& a = drawing.arcs[k];
        const bool lit = a.trees != 0;
        // An arc in several trees is drawn as parallel lines, one colour each.
        std::string color;
        for (std::size_t t = 0; t < drawing.trees.size(); ++t)
            if ((a.trees >> t) & 1u) color += (color.empty() ? "" : ":") + drawing.trees[t].color;
        if (color.empty()) color = "gray40";
        const std::string width = lit ? "2.5" : "1";
        // The junction point joins the two halves of one task: the hyperarc of the paper.
        out << fmt::format("  h{} [shape=point, width={}, color={}, label=\"\"];\n", k, lit ? "0.12" : "0.06",
                           quote(color.substr(0, color.find(':'))));
        out << fmt::format("  n{} -> h{} [color={}, penwidth={}];\n", id.at(a.parent), k, quote(color), width);
        out << fmt::format("  h{} -> n{} [color={}, penwidth={}, arrowhead=normal, arrowsize=0.6];\n", k,
                           id.at(a.first), quote(color), width);
        out << fmt::format("  h{} -> n{} [color={}, penwidth={}, arrowhead=normal, arrowsize=0.6];\n", k,
                           id.at(a.second), quote(color), width);
    }
    if (!drawing.trees.empty()) {
        out << "  subgraph cluster_legend { label=\"\"; style=invis;\n";
        for (std::size_t t = 0; t < drawing.trees.size(); ++t)
            out << fmt::format("    legend{} [shape=plaintext, style=\"\", label={}, fontcolor={}];\n", t,
                               quote(drawing.trees[t].label), quote(drawing.trees[t].color));
        out << "  }\n";
    }
    out << "}\n";
}

}  // namespace aoplan
