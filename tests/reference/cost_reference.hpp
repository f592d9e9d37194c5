#pragma once
// A brute-force reference for DESIGN §9, the cost of a plan under each criterion, written from
// the DESIGN and kept apart from the engine like brute_force.hpp (it shares only the Model and
// the reference's own task rules). Orders are enumerated explicitly: meant for small products
// (at most about 7 parts; a plan whose orders multiply past kMaxOrderPairs is refused).
//
// Definitions (what "cost" means here, exactly):
//
// - Task time of hyperarc (S -> S1 + S2) in mode m: costs.task[m], plus time[m] of every
//   attachment with parts on both sides (at least one part in S1 and one in S2: the task
//   releases or makes it), plus time[m] of the task annotation whose split is {S1, S2} (if any).
//   Disassembly-tree tasks are in disassembly mode, reassembly-tree tasks in assembly mode.
// - Replacement pieces: a piece replaced by a spare part or a spare module counts 1; a piece
//   rebuilt from spares counts one per part. replace cost = costs.replace × that number.
//
// - tasks:    the number of tasks, disassembly + reassembly (a full plan: its tree's tasks).
// - time:     the sum of task times + the replace cost (a full plan: the sum of its task times).
// - makespan: (longest root-to-tip path of task times in the disassembly tree) + (the replace
//             cost: the replacement phase is sequential) + (longest tip-to-root path of task
//             times in the reassembly tree). The path to tip t is the set of tasks whose node
//             holds t; an empty tree's longest path is 0. A full plan: its tree's longest path.
// - changes:  time + the least, over every linear order of the plan's tasks and every choice of
//             a moving direction per task, of
//                 tool_change      × (consecutive pairs whose tool sets differ)
//               + direction_change × (consecutive pairs whose chosen directions differ).
//             The linear orders of a repair plan are a disassembly order valid for the
//             disassembly tree followed by a reassembly order valid for the reassembly tree (one
//             sequence: the last disassembly task and the first reassembly task are
//             consecutive; the replacement in between changes nothing). A full plan: the linear
//             orders of its tree.
//   - A task's tool set is the tools of its requirement in its mode (attachments with parts on
//     both sides, united with the annotation's); the empty set is a tool set like any other.
//   - A task's moving side is its smaller side; when both have as many parts, the side that
//     does NOT hold the node's lowest-index part. Its direction choices: in disassembly, every d
//     along which the moving side leaves the other (no i in the moving side, j in the fixed
//     side with blocked(i, j, d)); in assembly, the opposite of each such d (it approaches).
//     A task with no choice (declared feasible by an annotation) has no direction and never
//     counts a direction change with either neighbour. Directions compare by name.
//
// Costs are doubles; with whole-second inputs every sum is exact.

#include <cstddef>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "aoplan/model/model.hpp"
#include "reference/brute_force.hpp"

namespace aoplan::reference {

enum class Criterion { tasks, time, makespan, changes };

[[nodiscard]] const char* to_string(Criterion c);

// A plan's changes criterion enumerates (disassembly orders) × (reassembly orders) pairs; more
// than this is refused (std::invalid_argument).
inline constexpr std::size_t kMaxOrderPairs = 2'000'000;

// --- one task -----------------------------------------------------------------------------------

[[nodiscard]] double task_time(const Model& m, Mode mode, const Hyperarc& task);
[[nodiscard]] std::set<std::string> task_tools(const Model& m, Mode mode, const Hyperarc& task);
// The side that moves: the one without the fixture part (DESIGN §11), else the smaller one, on
// a tie the one without the node's lowest part.
[[nodiscard]] Mask moving_side(const Model& m, const Hyperarc& task);
// The moving side's direction choices in `mode`, by increasing index; empty: no direction.
[[nodiscard]] std::vector<DirectionIndex> moving_directions(const Model& m, Mode mode, const Hyperarc& task);

// --- sequences ------------------------------------------------------------------------------------

struct Step {
    Hyperarc task;
    Mode mode = Mode::assembly;
    friend bool operator==(const Step&, const Step&) = default;
};

// Every linear order of the tree's tasks that respects it in `mode` (DESIGN §1), listed one by
// one (the empty tree has one, empty, order). Sorted.
[[nodiscard]] std::vector<std::vector<Hyperarc>> all_linear_orders(const Tree& t, Mode mode);

// tool_change × tool-set changes + direction_change × direction changes of one sequence with
// one direction per task: directions[k] must be one of moving_directions(step k), or nullopt
// exactly when it has none (std::invalid_argument otherwise).
[[nodiscard]] double change_penalty(const Model& m, const std::vector<Step>& sequence,
                                    const std::vector<std::optional<DirectionIndex>>& directions);

struct ChosenSequence {
    std::vector<Step> steps;
    std::vector<std::optional<DirectionIndex>> directions;
    double penalty = 0;  // change_penalty(steps, directions)
};

// The least change_penalty of this sequence over every choice of directions (a shortest path
// along the sequence: only consecutive directions interact), with a choice that attains it.
[[nodiscard]] ChosenSequence least_change_directions(const Model& m, const std::vector<Step>& sequence);

// The order and directions of least penalty among all a plan allows (see `changes` above);
// among equals, the first order in all_linear_orders order.
[[nodiscard]] ChosenSequence least_change_sequence(const Model& m, const ReferenceRepairPlan& plan);
[[nodiscard]] ChosenSequence least_change_sequence(const Model& m, const Tree& t, Mode mode);

// --- plans ------------------------------------------------------------------------------------------

// costs.replace × the replacement pieces of the plan.
[[nodiscard]] double replace_cost(const Model& m, const ReferenceRepairPlan& plan);
// The longest path of task times from the root to a tip (the same path read upwards in assembly).
[[nodiscard]] double longest_path(const Model& m, const Tree& t, Mode mode);

// The plan may carry only its ordered form (general_form is taken).
[[nodiscard]] double plan_cost(const Model& m, const ReferenceRepairPlan& plan, Criterion c);
// A full plan: a solution tree of the whole product in `mode`.
[[nodiscard]] double plan_cost(const Model& m, const Tree& t, Mode mode, Criterion c);

// The cost of every plan, in the order repair_plans / full_trees list them.
[[nodiscard]] std::vector<double> all_plan_costs(const Model& m, PartIndex faulty, Mask extra_spares_mask,
                                                 bool modules, const std::optional<Resources>& resources, Criterion c);
[[nodiscard]] std::vector<double> all_plan_costs(const Model& m, FaultyParts faulty, Mask extra_spares_mask,
                                                 bool modules, const std::optional<Resources>& resources, Criterion c);
[[nodiscard]] std::vector<double> all_plan_costs(const Model& m, Mode mode, const std::optional<Resources>& resources,
                                                 Criterion c);

// Every plan with its cost, cheapest first; equal costs in plan order (operator<). The K
// cheapest are the first K.
struct CostedRepairPlan {
    double cost = 0;
    ReferenceRepairPlan plan;
};
struct CostedTree {
    double cost = 0;
    Tree tree;
};
[[nodiscard]] std::vector<CostedRepairPlan> costed_repair_plans(const Model& m, PartIndex faulty,
                                                                Mask extra_spares_mask, bool modules,
                                                                const std::optional<Resources>& resources, Criterion c);
[[nodiscard]] std::vector<CostedRepairPlan> costed_repair_plans(const Model& m, FaultyParts faulty,
                                                                Mask extra_spares_mask, bool modules,
                                                                const std::optional<Resources>& resources, Criterion c);
[[nodiscard]] std::vector<CostedTree> costed_full_trees(const Model& m, Mode mode,
                                                        const std::optional<Resources>& resources, Criterion c);

}  // namespace aoplan::reference
