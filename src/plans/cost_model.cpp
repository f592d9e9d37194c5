#include "aoplan/plans/cost_model.hpp"

#include <algorithm>
#include <map>

namespace aoplan {

const char* to_string(Criterion c) {
    switch (c) {
        case Criterion::tasks: return "tasks";
        case Criterion::time: return "time";
        case Criterion::makespan: return "makespan";
        case Criterion::changes: return "changes";
    }
    return "";
}

std::optional<Criterion> parse_criterion(const std::string& name) {
    for (Criterion c : {Criterion::tasks, Criterion::time, Criterion::makespan, Criterion::changes})
        if (name == to_string(c)) return c;
    return std::nullopt;
}

CostModel::CostModel(const Feasibility& feasibility) : feasibility_(feasibility), costs_(feasibility.model().costs) {
    const Model& model = feasibility.model();
    for (Mode m : {Mode::assembly, Mode::disassembly})
        for (std::size_t k = 0; k < model.attachments.size(); ++k)
            if (model.attachments[k].time[m] != 0) timed_[m == Mode::assembly ? 0 : 1].push_back(k);
}

double CostModel::task_time(const PartSet& a, const PartSet& b, Mode mode) const {
    const Model& model = feasibility_.model();
    double t = costs_.task[mode];
    for (std::size_t k : timed_[mode == Mode::assembly ? 0 : 1]) {
        const PartSet& parts = feasibility_.attachment_parts()[k];
        if (parts.intersects(a) && parts.intersects(b)) t += model.attachments[k].time[mode];
    }
    if (const TaskAnnotation* note = feasibility_.annotation(a, b)) t += note->time[mode];
    return t;
}

double CostModel::replacement_cost(const Replacement& r, Criterion c) const {
    if (c == Criterion::tasks) return 0;
    const double pieces = r.kind == ReplacementKind::rebuilt_from_spares ? static_cast<double>(r.piece.size()) : 1.0;
    return pieces * costs_.replace;
}

namespace {

// Start and end of each task: a disassembly task waits for the one that made its subassembly,
// an assembly task for the tasks that made both its inputs; all start no earlier than `from`.
std::vector<ScheduledTask> timed(const std::vector<TaskStep>& steps, const std::vector<double>& times, Mode mode,
                                 double from) {
    std::map<PartSet, double> ready;  // when a subassembly is ready
    std::vector<ScheduledTask> out;
    for (std::size_t k = 0; k < steps.size(); ++k) {
        const TaskDetails& t = steps[k].details;
        double start = from;
        if (mode == Mode::disassembly) {
            auto it = ready.find(steps[k].node);
            if (it != ready.end()) start = it->second;
        } else {
            for (const PartSet* input : {&t.moving, &t.fixed}) {
                auto it = ready.find(*input);
                if (it != ready.end()) start = std::max(start, it->second);
            }
        }
        const double end = start + times[k];
        if (mode == Mode::disassembly) {
            ready[t.moving] = end;
            ready[t.fixed] = end;
        } else {
            ready[steps[k].node] = end;
        }
        out.push_back({start, end, 0});
    }
    return out;
}

double latest_end(const std::vector<ScheduledTask>& tasks, double from) {
    for (const ScheduledTask& t : tasks) from = std::max(from, t.end);
    return from;
}

// The schedule is in seconds whatever the criterion (schemas/defs.schema.json): under `tasks`
// the breakdown counts tasks, but a task still takes its time on the bench.
Schedule schedule_of(const RepairPlan& plan, const std::vector<double>& disassembly_times,
                     const std::vector<double>& replacement_times, const std::vector<double>& reassembly_times) {
    Schedule s;
    s.disassembly = timed(plan.disassembly, disassembly_times, Mode::disassembly, 0);
    double at = latest_end(s.disassembly, 0);
    for (double c : replacement_times) {
        s.replacements.push_back({at, at + c, 0});
        at += c;
    }
    s.reassembly = timed(plan.reassembly, reassembly_times, Mode::assembly, at);
    s.makespan = latest_end(s.reassembly, at);
    // Lanes: tasks by start time (ties in the plan's order), each on the lane free longest.
    std::vector<ScheduledTask*> all;
    for (auto* part : {&s.disassembly, &s.replacements, &s.reassembly})
        for (ScheduledTask& t : *part) all.push_back(&t);
    std::stable_sort(all.begin(), all.end(), [](const ScheduledTask* a, const ScheduledTask* b) { return a->start < b->start; });
    std::vector<double> free_at;  // per lane
    for (ScheduledTask* t : all) {
        if (t->end == t->start && !free_at.empty()) {  // takes no time: no lane of its own
            t->lane = static_cast<std::size_t>(std::min_element(free_at.begin(), free_at.end()) - free_at.begin());
            continue;
        }
        std::size_t lane = free_at.size();
        for (std::size_t k = 0; k < free_at.size(); ++k)
            if (free_at[k] <= t->start && (lane == free_at.size() || free_at[k] < free_at[lane])) lane = k;
        if (lane == free_at.size()) free_at.push_back(0);
        free_at[lane] = t->end;
        t->lane = lane;
    }
    s.lanes = free_at.size();
    return s;
}

struct Sequence {
    std::vector<const TaskStep*> steps;
    std::vector<double> times;
};

void count_changes(const Sequence& seq, const Feasibility& f, PlanCost& cost) {
    for (std::size_t k = 1; k < seq.steps.size(); ++k) {
        const TaskDetails& a = seq.steps[k - 1]->details;
        const TaskDetails& b = seq.steps[k]->details;
        if (a.requirement.tools != b.requirement.tools) ++cost.tool_changes;
        // A task with no free direction (declared feasible) has no direction to change from.
        if (!a.directions.empty() && !b.directions.empty() &&
            f.model().directions[a.directions[0]].name != f.model().directions[b.directions[0]].name)
            ++cost.direction_changes;
    }
}

double sum(const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s;
}

std::vector<double> times_of(const std::vector<TaskStep>& steps, const CostModel& costs, Criterion c) {
    std::vector<double> out;
    for (const TaskStep& s : steps) out.push_back(costs.task_weight(s.details.moving, s.details.fixed, s.details.mode, c));
    return out;
}

}  // namespace

PlanCost evaluate(const RepairPlan& plan, Criterion criterion, const CostModel& costs) {
    PlanCost out;
    out.criterion = criterion;
    const Criterion timing = criterion == Criterion::tasks ? Criterion::tasks : Criterion::time;
    out.disassembly_times = times_of(plan.disassembly, costs, timing);
    out.reassembly_times = times_of(plan.reassembly, costs, timing);
    for (const Replacement& r : plan.replacements) out.replacement_costs.push_back(costs.replacement_cost(r, timing));
    const double replacing = sum(out.replacement_costs);
    if (timing == Criterion::time) {
        out.schedule = schedule_of(plan, out.disassembly_times, out.replacement_costs, out.reassembly_times);
    } else {
        std::vector<double> replacement_seconds;
        for (const Replacement& r : plan.replacements) replacement_seconds.push_back(costs.replacement_cost(r, Criterion::time));
        out.schedule = schedule_of(plan, times_of(plan.disassembly, costs, Criterion::time), replacement_seconds,
                                   times_of(plan.reassembly, costs, Criterion::time));
    }
    out.critical_path = out.schedule.makespan;
    switch (criterion) {
        case Criterion::tasks:
        case Criterion::time: out.total = sum(out.disassembly_times) + replacing + sum(out.reassembly_times); break;
        case Criterion::makespan: out.total = out.critical_path; break;
        case Criterion::changes: {
            Sequence seq;
            for (const TaskStep& s : plan.disassembly) seq.steps.push_back(&s);
            for (const TaskStep& s : plan.reassembly) seq.steps.push_back(&s);
            count_changes(seq, costs.feasibility(), out);
            out.total = sum(out.disassembly_times) + replacing + sum(out.reassembly_times) +
                        static_cast<double>(out.tool_changes) * costs.costs().tool_change +
                        static_cast<double>(out.direction_changes) * costs.costs().direction_change;
            break;
        }
    }
    return out;
}

PlanCost evaluate(const AssemblyPlan& plan, Criterion criterion, const CostModel& costs) {
    RepairPlan as_repair;
    (plan.mode == Mode::assembly ? as_repair.reassembly : as_repair.disassembly) = plan.tasks;
    return evaluate(as_repair, criterion, costs);
}

}  // namespace aoplan
