#include "aoplan/io/dot_writer.hpp"

#include <unordered_map>
#include <unordered_set>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "aoplan/io/html_text.hpp"

namespace aoplan {

Drawing drawing_of(const AndOrGraph& graph, std::string title) {
    Drawing d;
    d.title = std::move(title);
    for (NodeId n = 0; n < graph.node_count(); ++n) d.nodes.push_back(graph.parts(n));
    for (std::size_t k = 0; k < graph.hyperarc_count(); ++k) {
        const Hyperarc& h = graph.hyperarc(k);
        d.arcs.push_back({graph.parts(h.parent), graph.parts(h.first), graph.parts(h.second), 0, {}});
    }
    return d;
}

namespace {

// "3. +z; bolts-M; hex-4, torque 5": the step's number, direction, fasteners and tools.
std::string step_note(const Model& model, const TaskStep& step, std::size_t number) {
    const TaskDetails& t = step.details;
    std::string note = fmt::format("{}.", number);
    if (!t.directions.empty()) note += fmt::format(" {}", model.directions[t.directions[0]].name);
    if (!t.attachments.empty()) {
        std::string names;
        for (auto k : t.attachments) names += (names.empty() ? "" : ", ") + model.attachments[k].id;
        note += fmt::format("; {}", names);
    }
    if (!t.requirement.empty()) note += fmt::format("; {}", describe(t.requirement));
    return note;
}


}  // namespace

void highlight(Drawing& drawing, const Model& model, const std::vector<TaskStep>& tasks, std::size_t first_step,
               std::string label, std::string color) {
    const unsigned bit = 1u << drawing.trees.size();
    drawing.trees.push_back({std::move(label), std::move(color)});
    std::unordered_set<PartSet> nodes(drawing.nodes.begin(), drawing.nodes.end());
    auto add_node = [&](const PartSet& s) {
        if (nodes.insert(s).second) drawing.nodes.push_back(s);
    };
    std::size_t number = first_step;
    for (const TaskStep& step : tasks) {
        const PartSet& moving = step.details.moving;
        const PartSet& fixed = step.details.fixed;
        add_node(step.node);
        add_node(moving);
        add_node(fixed);
        Drawing::Arc* arc = nullptr;
        for (Drawing::Arc& a : drawing.arcs)
            if (a.parent == step.node && (a.first == moving || a.second == moving)) arc = &a;
        if (!arc) arc = &drawing.arcs.emplace_back(Drawing::Arc{step.node, fixed, moving, 0, {}});
        arc->trees |= bit;
        arc->notes.emplace_back(drawing.trees.size() - 1, step_note(model, step, number++));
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
        // Each step's note in its tree's colour.
        std::string notes;
        for (const auto& [tree, text] : a.notes)
            notes += fmt::format("{}<font color=\"{}\">{}</font>", notes.empty() ? "" : "<br/>", drawing.trees[tree].color,
                                 html_escaped(text));
        out << fmt::format("  h{} [shape=point, width={}, color={}, label=\"\"{}];\n", k, lit ? "0.12" : "0.06",
                           quote(color.substr(0, color.find(':'))),
                           notes.empty() ? std::string() : fmt::format(", xlabel=<{}>, fontname=\"Helvetica\", fontsize=10", notes));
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
