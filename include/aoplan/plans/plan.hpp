#pragma once
// Plans as the writers see them: tasks in one valid order, each with what it does.

#include <vector>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/graph/and_or_graph.hpp"
#include "aoplan/search/solution_tree.hpp"

namespace aoplan {

struct TaskStep {
    PartSet node;  // the subassembly split (disassembly) or made (assembly)
    TaskDetails details;
};

// A full assembly or disassembly of the product: one solution tree, in one valid order.
struct AssemblyPlan {
    Mode mode = Mode::assembly;
    std::vector<TaskStep> tasks;
};

enum class ReplacementKind { spare_part, spare_module, rebuilt_from_spares };

[[nodiscard]] const char* to_string(ReplacementKind k);

struct Replacement {
    ReplacementKind kind = ReplacementKind::spare_part;
    PartSet piece;  // R: a piece holding a faulty part, as taken out
};

struct RepairPlan {
    PartSet faulty;
    std::vector<TaskStep> disassembly;
    // Per disassembly task, the piece it set aside (holding no faulty part); empty for a task
    // that split a piece into two that both still hold faulty parts.
    std::vector<PartSet> removed;
    std::vector<Replacement> replacements;  // one per piece holding faulty parts
    std::vector<TaskStep> reassembly;
};

// The tasks of a tree of `graph`, in the order SolutionTree::task_order gives for its mode.
[[nodiscard]] std::vector<TaskStep> task_steps(const SolutionTree& tree, const AndOrGraph& graph);

}  // namespace aoplan
