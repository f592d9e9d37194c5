#pragma once
// The best plans under `changes` (DESIGN §9), whose cost depends on the order of the tasks and
// on the direction each one moves along, not only on the trees: A* over partial sequences.
//
// A state is a partial plan: the nodes still to be split, the tasks chosen so far, and the
// tools and direction of the task at each open end of the sequence. Disassembly is built
// forward in time; reassembly backward from the finished product (the reverse of a valid
// assembly order is a valid top-down order, and changes between neighbours do not care about
// direction of time), which lets both phases use the same admissible bound: the least total
// time of the subtrees still to be chosen (tree dynamic programming), plus, during disassembly,
// one cheapest join per piece that will have to go back and the least replacement cost. The
// first complete plan popped is optimal; later ones, distinct plans, are the next best.

#include <optional>
#include <vector>

#include "aoplan/deadline.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/replace_part.hpp"

namespace aoplan {

struct SequenceSearchResult {
    std::vector<RankedPlan> plans;  // cheapest first
    bool proven_optimal = true;     // false when the deadline stopped the search
    std::size_t states = 0;         // states expanded
};

// Repair plans: the K cheapest (distinct plans, each in its best order).
[[nodiscard]] SequenceSearchResult best_repair_sequences(ReplacePart& repair, const CostModel& costs, std::size_t k,
                                                          const Deadline& deadline);

// Full assembly or disassembly plans of the whole product.
struct RankedAssembly {
    AssemblyPlan plan;
    PlanCost cost;
};
struct AssemblySequenceResult {
    std::vector<RankedAssembly> plans;
    bool proven_optimal = true;
    std::size_t states = 0;
};
[[nodiscard]] AssemblySequenceResult best_assembly_sequences(const Feasibility& feasibility, Mode mode,
                                                             const CostModel& costs, std::size_t k,
                                                             const Deadline& deadline);

}  // namespace aoplan
