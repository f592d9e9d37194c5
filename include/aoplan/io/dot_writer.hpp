#pragma once
// The AND/OR graph as a Graphviz drawing, like figure 2 of the paper: nodes labelled by their
// parts, each hyperarc a small junction joining the two halves of its task, and solution trees
// (a chosen plan) drawn over it in colour.

#include <ostream>
#include <string>
#include <vector>

#include "aoplan/and_or_graph.hpp"
#include "aoplan/plan.hpp"

namespace aoplan {

struct Drawing {
    struct Arc {
        PartSet parent, first, second;
        unsigned trees = 0;  // bit k set: the arc is in trees[k]
    };
    struct Tree {
        std::string label;  // e.g. "disassembly"
        std::string color;  // a Graphviz colour name
    };
    std::string title;
    std::vector<PartSet> nodes;
    std::vector<Arc> arcs;
    std::vector<Tree> trees;
};

// Everything `graph` has expanded so far.
[[nodiscard]] Drawing drawing_of(const AndOrGraph& graph, std::string title);
// Highlights the tasks of a plan; arcs and nodes the drawing lacks are added.
void highlight(Drawing& drawing, const std::vector<TaskStep>& tasks, std::string label, std::string color);

void write_dot(std::ostream& out, const Model& model, const Drawing& drawing);

}  // namespace aoplan
