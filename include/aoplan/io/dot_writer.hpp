#pragma once
// The AND/OR graph as a Graphviz drawing, like figure 2 of the paper: nodes labelled by their
// parts, each hyperarc a small junction joining the two halves of its task, and solution trees
// (a chosen plan) drawn over it in colour.

#include <ostream>
#include <string>
#include <vector>

#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/plans/plan.hpp"

namespace aoplan {

struct Drawing {
    struct Arc {
        PartSet parent, first, second;
        unsigned trees = 0;  // bit k set: the arc is in trees[k]
        // Beside the junction, one line per plan step on it (the index of its tree, the text):
        // the step's number, direction, fasteners and tools.
        std::vector<std::pair<std::size_t, std::string>> notes;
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
// Highlights the tasks of a plan, numbered from `first_step` as in the work order, each with its
// direction, fasteners and tools; arcs and nodes the drawing lacks are added.
void highlight(Drawing& drawing, const Model& model, const std::vector<TaskStep>& tasks, std::size_t first_step,
               std::string label, std::string color);

// The whole graph is drawn only up to this many hyperarcs: Graphviz lays that out in a second or
// two (a 14-part chain's 455 take 6 s, a 7-part complete product's 966 take 10 s, and more take
// minutes), and a drawing beyond it is a picture nobody can read.
inline constexpr std::size_t max_drawn_hyperarcs = 300;

void write_dot(std::ostream& out, const Model& model, const Drawing& drawing);

}  // namespace aoplan
