#include "aoplan/plans/plan.hpp"

namespace aoplan {

const char* to_string(ReplacementKind k) {
    switch (k) {
        case ReplacementKind::spare_part: return "spare_part";
        case ReplacementKind::spare_module: return "spare_module";
        case ReplacementKind::rebuilt_from_spares: return "rebuilt_from_spares";
    }
    return "";
}

std::vector<TaskStep> task_steps(const SolutionTree& tree, const AndOrGraph& graph) {
    std::vector<TaskStep> out;
    for (std::size_t k : tree.task_order(graph.mode())) {
        const Hyperarc& h = graph.hyperarc(tree.vertices[k].arc);
        out.push_back({graph.parts(h.parent),
                       graph.feasibility().details(graph.parts(h.first), graph.parts(h.second), graph.mode())});
    }
    return out;
}

}  // namespace aoplan
