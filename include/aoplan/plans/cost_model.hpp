#pragma once
// What plans cost (DESIGN §9): task times from the model's costs and the attachments' and
// annotations' times, and the four criteria that compare plans.

#include <optional>
#include <string>
#include <vector>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/plans/plan.hpp"

namespace aoplan {

enum class Criterion { tasks, time, makespan, changes };

[[nodiscard]] const char* to_string(Criterion c);
[[nodiscard]] std::optional<Criterion> parse_criterion(const std::string& name);

class CostModel {
public:
    explicit CostModel(const Feasibility& feasibility);

    [[nodiscard]] const Feasibility& feasibility() const { return feasibility_; }
    [[nodiscard]] const Costs& costs() const { return costs_; }

    // costs.task[mode] plus the time of every attachment the task releases or makes plus the
    // time of its annotation.
    [[nodiscard]] double task_time(const PartSet& a, const PartSet& b, Mode mode) const;
    // What a task adds to a plan under a tree criterion: 1 for `tasks`, its time otherwise.
    [[nodiscard]] double task_weight(const PartSet& a, const PartSet& b, Mode mode, Criterion c) const {
        return c == Criterion::tasks ? 1.0 : task_time(a, b, mode);
    }
    // A spare part or module counts once, a piece rebuilt from spares once per part; nothing
    // under `tasks`.
    [[nodiscard]] double replacement_cost(const Replacement& r, Criterion c) const;
    [[nodiscard]] double replacement_cost(const std::vector<Replacement>& rs, Criterion c) const {
        double total = 0;
        for (const Replacement& r : rs) total += replacement_cost(r, c);
        return total;
    }
    // The least any assembly task costs under the criterion: every reassembly join costs at
    // least this, which makes the lower bounds of the repair searches.
    [[nodiscard]] double least_task_weight(Mode mode, Criterion c) const {
        return c == Criterion::tasks ? 1.0 : costs_.task[mode];
    }

private:
    const Feasibility& feasibility_;
    Costs costs_;
    // Per mode, the attachments whose time in that mode is not zero: the only ones a task's
    // time has to look for (weights are asked for every hyperarc a search meets).
    std::vector<std::size_t> timed_[2];
};

// A plan's cost, broken down for people.
// When each task of a plan is done if independent subassemblies are worked on at once (the
// `makespan` reading of DESIGN §9): a disassembly task starts when the task that made its
// subassembly ends, the replacements follow the whole disassembly one after another, and a
// reassembly task starts when both its inputs are ready. Lanes: each task on one of as few
// workers as the overlaps need (a new lane only when every lane is busy at the task's start).
struct ScheduledTask {
    double start = 0;
    double end = 0;
    std::size_t lane = 0;
};
struct Schedule {
    std::vector<ScheduledTask> disassembly;  // in the plan's order
    std::vector<ScheduledTask> replacements;
    std::vector<ScheduledTask> reassembly;
    std::size_t lanes = 0;
    double makespan = 0;
};

struct PlanCost {
    Criterion criterion = Criterion::time;
    double total = 0;
    std::vector<double> disassembly_times;  // per task, in seconds
    std::vector<double> reassembly_times;
    std::vector<double> replacement_costs;
    std::size_t tool_changes = 0;  // counted under `changes` only
    std::size_t direction_changes = 0;
    double critical_path = 0;  // the makespan of the plan, whatever the criterion
    Schedule schedule;         // its tasks' start and end times (the critical path is its makespan)
};

// Costs a plan as it stands: its tasks in their order, each moving along its first listed
// direction (what `changes` counts).
[[nodiscard]] PlanCost evaluate(const RepairPlan& plan, Criterion criterion, const CostModel& costs);
[[nodiscard]] PlanCost evaluate(const AssemblyPlan& plan, Criterion criterion, const CostModel& costs);

}  // namespace aoplan
