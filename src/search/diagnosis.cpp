#include "aoplan/search/diagnosis.hpp"

#include <deque>
#include <unordered_set>

#include <fmt/format.h>

namespace aoplan {

std::string explain_no_solution(SearchSpace& space, NodeId root, std::size_t max_dead_ends, std::size_t max_splits) {
    AndOrGraph& graph = space.graph();
    const Model& model = graph.model();
    const Feasibility& feasibility = graph.feasibility();
    const Mode mode = graph.mode();
    // Breadth first, so the dead ends nearest the root (the ones a user meets first) come first.
    std::deque<NodeId> queue{root};
    std::unordered_set<NodeId> seen{root};
    std::string out;
    std::size_t dead_ends = 0;
    std::size_t visited = 0;
    while (!queue.empty() && dead_ends < max_dead_ends && visited < 10000) {
        const NodeId n = queue.front();
        queue.pop_front();
        ++visited;
        if (space.solvable(n)) continue;
        const ArcRange arcs = graph.hyperarcs(n);
        if (arcs.begin == arcs.end) {
            ++dead_ends;
            const auto splits = graph.admissible_splits(n);
            if (splits.empty()) {
                out += fmt::format("  {} cannot be split into two connected, stable subassemblies\n", model.braced(graph.parts(n)));
                continue;
            }
            out += fmt::format("  at {} no {} task is feasible:\n", model.braced(graph.parts(n)), to_string(mode));
            std::size_t shown = 0;
            for (const Split& s : splits) {
                if (shown++ == max_splits) {
                    out += fmt::format("    ... and {} more splits\n", splits.size() - max_splits);
                    break;
                }
                const TaskDetails t = feasibility.details(s.first, s.second, mode);
                out += fmt::format("    {} from {}: {}\n", model.braced(t.moving), model.braced(t.fixed),
                                   feasibility.explain(s.first, s.second, mode));
            }
            continue;
        }
        for (std::size_t k = arcs.begin; k < arcs.end; ++k) {
            const Hyperarc h = graph.hyperarc(k);
            for (NodeId c : {h.first, h.second})
                if (!space.solvable(c) && seen.insert(c).second) queue.push_back(c);
        }
    }
    if (out.empty()) out = "  every way through the graph ends at a subassembly that cannot be taken further\n";
    return out;
}

}  // namespace aoplan
