#pragma once
// A literal, list-based transcription of SOLVE-ASSEMBLY and SOLVE-TASK (figures 4 and 5 of
// Homem de Mello & Sanderson, "Planning repair sequences using the AND/OR graph representation
// of assembly plans"): the baseline the engine's counting and enumeration are measured against
// (bench/graph_bench.cpp, docs/PERFORMANCE.md). Nothing is memoised: a subassembly reached
// along two paths is solved twice, as in the paper.
//
// Reading of the figures:
//  - a solution tree is the list (a task subtrees...): a node, the task leaving it (empty at a
//    goal: the trivial tree containing only node a) and the trees of the task's two nodes;
//    trees share their subtrees, as Lisp lists share their tails;
//  - "list of tasks that are descendants of a in mode m" is the plain subset loop: every split
//    of a into two admissible halves (connected, not listed unstable), the half holding the
//    lowest part of a first, in the order of the subset masks;
//  - FEASIBLEP is the library's Feasibility::is_task, GOALP a GoalSet;
//  - UNION of two lists of solutions appends them (the trees are distinct by construction, so
//    there is nothing to remove), and in SOLVE-TASK it collects each node's list of solutions
//    as one element of list-of-node-solutions;
//  - MULTIPLY of a list of lists is their Cartesian product: every way of taking one element
//    from each list, as a list.
// Lists are std::list, as cons lists are: each element its own allocation.

#include <cstddef>
#include <list>
#include <memory>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/graph/goal_set.hpp"
#include "aoplan/model/part_set.hpp"

namespace aoplan::paper {

struct Tree;
using TreePtr = std::shared_ptr<const Tree>;
using TreeList = std::list<TreePtr>;

// A task: the split of a into first (holding a's lowest part) and second.
struct Task {
    PartSet a;
    PartSet first;
    PartSet second;
};

struct Tree {
    PartSet node;
    bool trivial = true;  // a goal: no task leaves it
    Task task;            // when not trivial
    TreeList subtrees;    // when not trivial: the trees of task.first and task.second
};

class SolveAssembly {
public:
    // Keeps references: both must outlive it.
    SolveAssembly(const Feasibility& feasibility, const GoalSet& goals) : feasibility_(feasibility), goals_(goals) {}

    // SOLVE-ASSEMBLY(a m resources): the list of all solution trees of a (the resources are the
    // feasibility's).
    [[nodiscard]] TreeList solve_assembly(const PartSet& a, Mode m);
    // SOLVE-TASK(t m resources): all solution trees whose root hyperarc is t, each as the list
    // of the trees of t's nodes.
    [[nodiscard]] std::list<TreeList> solve_task(const Task& t, Mode m);

    // "list of tasks that are descendants of a in mode m": the plain subset loop.
    [[nodiscard]] std::list<Task> descendant_tasks(const PartSet& a) const;
    // "list of nodes that are descendants of t".
    [[nodiscard]] static std::list<PartSet> descendant_nodes(const Task& t) { return {t.first, t.second}; }

    // SOLVE-ASSEMBLY calls since construction (every subassembly is solved as often as it is
    // reached).
    [[nodiscard]] std::size_t calls() const { return calls_; }

private:
    const Feasibility& feasibility_;
    const GoalSet& goals_;
    std::size_t calls_ = 0;
};

// UNION(x y) of lists of solutions: y appended to x.
template <class T>
[[nodiscard]] std::list<T> list_union(std::list<T> x, std::list<T> y) {
    x.splice(x.end(), y);
    return x;
}

// MULTIPLY(list-of-node-solutions): every list holding one element of each list, the last
// list's element varying fastest. MULTIPLY of no lists is the list holding the empty list.
[[nodiscard]] std::list<TreeList> multiply(const std::list<TreeList>& lists);

// The tasks of a tree (its non-trivial vertices).
[[nodiscard]] std::size_t task_count(const Tree& t);

}  // namespace aoplan::paper
