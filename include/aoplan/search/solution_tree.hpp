#pragma once
// One solution tree: from its root node, one hyperarc chosen at every non-goal node, down to
// goal nodes (the tips). Vertices are stored in preorder.

#include <cstddef>
#include <vector>

#include "aoplan/graph/and_or_graph.hpp"

namespace aoplan {

struct SolutionTree {
    static constexpr std::size_t tip = static_cast<std::size_t>(-1);
    struct Vertex {
        NodeId node = 0;
        std::size_t arc = tip;  // the chosen hyperarc, or `tip` at a goal node
        int first = -1;         // vertex indices of the two halves
        int second = -1;
    };
    std::vector<Vertex> vertices;

    [[nodiscard]] std::size_t task_count() const;
    [[nodiscard]] std::vector<NodeId> tips() const;
    // The vertices that are tasks, in an order valid for the mode: in disassembly a task after
    // the one that produced its subassembly (preorder), in assembly after the tasks that built
    // both its inputs (postorder).
    [[nodiscard]] std::vector<std::size_t> task_order(Mode mode) const;
};

}  // namespace aoplan
