#include "aoplan/search/diagnosis.hpp"

#include <deque>
#include <unordered_set>

#include <fmt/format.h>

#include "aoplan/graph/split_enumerator.hpp"

namespace aoplan {
namespace {

// What stops each split of a dead end, `splits` being its admissible splits.
void explain_dead_end(std::string& out, const Feasibility& feasibility, Mode mode, const PartSet& parts,
                      const std::vector<Split>& splits, std::size_t max_splits) {
    const Model& model = feasibility.model();
    if (splits.empty()) {
        out += fmt::format("  {} cannot be split into two connected, stable subassemblies\n", model.braced(parts));
        return;
    }
    out += fmt::format("  at {} no {} task is feasible:\n", model.braced(parts), to_string(mode));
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
}

const char* const no_dead_end = "  every way through the graph ends at a subassembly that cannot be taken further\n";

}  // namespace

std::string explain_no_solution(SearchSpace& space, NodeId root, std::size_t max_dead_ends, std::size_t max_splits) {
    AndOrGraph& graph = space.graph();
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
            explain_dead_end(out, graph.feasibility(), graph.mode(), graph.parts(n), graph.admissible_splits(n), max_splits);
            continue;
        }
        for (std::size_t k = arcs.begin; k < arcs.end; ++k) {
            const Hyperarc h = graph.hyperarc(k);
            for (NodeId c : {h.first, h.second})
                if (!space.solvable(c) && seen.insert(c).second) queue.push_back(c);
        }
    }
    if (out.empty()) out = no_dead_end;
    return out;
}

std::string explain_dead_ends(const Feasibility& feasibility, Mode mode, const std::vector<PartSet>& dead_ends,
                              std::size_t max_dead_ends, std::size_t max_splits) {
    const SplitEnumerator splitter(feasibility, Pieces::singletons(feasibility.part_count()),
                                   feasibility.graph_settings().generator);
    std::string out;
    for (std::size_t k = 0; k < dead_ends.size() && k < max_dead_ends; ++k)
        explain_dead_end(out, feasibility, mode, dead_ends[k], splitter.admissible_splits(dead_ends[k]), max_splits);
    if (out.empty()) out = no_dead_end;
    return out;
}

}  // namespace aoplan
