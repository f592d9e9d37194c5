#include "aoplan/search/solution_tree.hpp"

namespace aoplan {

std::size_t SolutionTree::task_count() const {
    std::size_t n = 0;
    for (const Vertex& v : vertices) n += v.arc != tip ? 1 : 0;
    return n;
}

std::vector<NodeId> SolutionTree::tips() const {
    std::vector<NodeId> out;
    for (const Vertex& v : vertices)
        if (v.arc == tip) out.push_back(v.node);
    return out;
}

std::vector<std::size_t> SolutionTree::task_order(Mode mode) const {
    std::vector<std::size_t> out;
    if (mode == Mode::disassembly) {
        for (std::size_t k = 0; k < vertices.size(); ++k)
            if (vertices[k].arc != tip) out.push_back(k);
        return out;
    }
    // Postorder without recursion: reversed "root, second, first" preorder.
    std::vector<std::size_t> stack{0};
    while (!stack.empty() && !vertices.empty()) {
        const std::size_t k = stack.back();
        stack.pop_back();
        if (vertices[k].arc == tip) continue;
        out.push_back(k);
        stack.push_back(static_cast<std::size_t>(vertices[k].first));
        stack.push_back(static_cast<std::size_t>(vertices[k].second));
    }
    return {out.rbegin(), out.rend()};
}

}  // namespace aoplan
