#include "aoplan/repair/repair_session.hpp"

#include <algorithm>
#include <chrono>
#include <cstddef>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "aoplan/errors.hpp"
#include "aoplan/model/suggest.hpp"
#include "aoplan/repair/plan_ranking.hpp"
#include "aoplan/repair/replace_part.hpp"

namespace aoplan {
namespace {

std::string task_label(const Model& model, const BenchTask& t) {
    return fmt::format("{} {} {}", model.braced(t.moving), t.mode == Mode::disassembly ? "from" : "to", model.braced(t.fixed));
}


bool same_split(const BenchTask& t, const TaskStep& step, Mode mode) {
    if (t.mode != mode) return false;
    const PartSet& a = step.details.moving;
    const PartSet& b = step.details.fixed;
    return (t.moving == a && t.fixed == b) || (t.moving == b && t.fixed == a);
}

bool uses_tool(const TaskStep& step, const std::string& tool) { return step.details.requirement.tools.count(tool) != 0; }

bool on(const std::vector<PartSet>& bench, const PartSet& piece) {
    return std::find(bench.begin(), bench.end(), piece) != bench.end();
}

// Criteria under which what remains of a best plan is a best plan from where it leaves the
// work: a plan's cost is the sum of its steps', each independent of the others.
bool additive(Criterion c) { return c == Criterion::tasks || c == Criterion::time; }

std::string braced_list(const Model& model, const std::vector<PartSet>& pieces) {
    std::vector<std::string> names;
    for (const PartSet& p : pieces) names.push_back(model.braced(p));
    return fmt::format("{}", fmt::join(names, " "));
}

std::string trimmed(std::string s) {
    while (!s.empty() && s.back() == '\n') s.pop_back();
    return s;
}

// The tasks in `mode` of `before` that are none under `now`, for a graph built on `before` to
// become that of `now` (AndOrGraph::narrow). `now` is `before` after events, which change
// feasibility only thus (DESIGN §3): an attachment seized stops its disassembly tasks, a tool
// lost stops the tasks of the attachments needing it (rule 5), and a failed task is
// forbidden; the connection graph, the blocking, the stability and the costs stay. So a task
// of `before` is none under `now` when it crosses an attachment that stops under `now` and did
// not under `before`, is one of the `failed` now, or has an annotation (whose requirement may
// no longer fit: judged again). Only a node that holds two parts of such an attachment, is the
// subassembly of a failed task, or (with annotations) any node, may lose a task.
AndOrGraph::RuledOut ruled_out(const Feasibility& before, const Feasibility& now, Mode mode, std::vector<FailedTask> failed) {
    std::vector<PartSet> stopped;
    for (std::size_t k = 0; k < now.attachment_parts().size(); ++k)
        if (now.attachment_stops(k, mode) && !before.attachment_stops(k, mode)) stopped.push_back(now.attachment_parts()[k]);
    failed.erase(std::remove_if(failed.begin(), failed.end(), [&](const FailedTask& t) { return t.mode != mode; }), failed.end());
    const bool annotated = !now.model().tasks.empty();
    std::vector<PartSet> failed_nodes;
    for (const FailedTask& t : failed) failed_nodes.push_back(t.first | t.second);
    AndOrGraph::RuledOut out;
    out.parted = std::move(stopped);
    if (!annotated && failed.empty()) return out;
    out.node = [annotated, failed_nodes = std::move(failed_nodes)](const PartSet& node) {
        return annotated || std::find(failed_nodes.begin(), failed_nodes.end(), node) != failed_nodes.end();
    };
    // Asked later, as the search reaches each node, under the feasibility of the latest event:
    // it rules out at least what `now` does, so judging the annotations under it rules out the
    // same.
    out.task = [mode, annotated, failed = std::move(failed)](const Feasibility& now, const PartSet& a, const PartSet& b) {
        for (const FailedTask& t : failed)
            if ((t.first == a && t.second == b) || (t.first == b && t.second == a)) return true;
        return annotated && now.annotation(a, b) != nullptr && !now.is_task(a, b, mode);
    };
    return out;
}


// How far past the first plan's cost a repair's start expands its disassembly graph (every node
// of a plan costing up to 1.2 times as much): the replan after an event that makes the best
// plan dearer by up to that much (an attachment found seized, a task failed) then expands no
// node. On examples/sparse40.json the start takes 1.57 times the instructions it took without,
// the start and one seizure's replan together 0.89 times (docs/PERFORMANCE.md, "Service").
// Further on, the expansion at the start grows faster than what it saves later.
constexpr double start_look_ahead = 0.2;

}  // namespace

struct RepairSession::Compiled {
    Compiled(Model m, std::optional<Resources> resources) : model(std::move(m)), feasibility(model, std::move(resources)), costs(feasibility) {}
    Model model;
    Feasibility feasibility;
    CostModel costs;
};

RepairSession::RepairSession(std::shared_ptr<const Model> model, RepairSetup setup, ReplanLimits limits)
    : model_(std::move(model)), setup_(std::move(setup)), limits_(limits) {
    if (setup_.faulty.empty()) throw InputError("", "/faulty", "no faulty part");
    state_.faulty = setup_.faulty;
    state_.resources = setup_.resources;
    compiled_ = compile(state_);
    outcome_ = replan(*compiled_, disassembly_, state_, start_look_ahead);
}

RepairSession::~RepairSession() = default;

std::unique_ptr<RepairSession::Compiled> RepairSession::compile(const RepairState& state) const {
    auto c = std::make_unique<Compiled>(model_now(*model_, state), resources_now(model_->resources, state));
    forbid_failed(c->feasibility, state);
    return c;
}

RepairOutcome RepairSession::replan(Compiled& c, std::shared_ptr<RepairDisassembly>& kept, const RepairState& state,
                                    double look_ahead) const {
    const Deadline deadline = limits_.time_limit > 0 ? Deadline(std::chrono::duration<double>(limits_.time_limit)) : Deadline();
    GraphSettings settings = c.feasibility.graph_settings();
    settings.stop = TerminationCondition(deadline, limits_.stop);
    settings.time_limit = limits_.time_limit;
    settings.memory_limit = limits_.memory_limit;
    c.feasibility.set_graph_settings(settings);
    RepairOutcome out;
    try {
        // The ranking and the reason of `replan --best` (repair/plan_ranking.hpp); a ranking
        // cut short by the time limit throws, and says so below.
        const RepairRequest request = request_from(state, {}, setup_.use_modules);
        if (!kept || !kept->serves(c.feasibility, request)) kept = std::make_shared<RepairDisassembly>(c.feasibility, request);
        ReplacePart repair(c.feasibility, request, kept);
        RepairPlanRanking ranking = rank_repair_plans(repair, c.costs, setup_.criterion, 1, deadline, limits_.time_limit, look_ahead);
        out.proven_optimal = ranking.proven_optimal;
        if (!ranking.plans.empty())
            out.best = std::move(ranking.plans.front());
        else
            out.no_plan = trimmed(no_repair_plan_reason(c.model, state.faulty, repair));
    } catch (const LimitExceeded& e) {
        out.best.reset();
        out.proven_optimal = false;
        out.no_plan = trimmed(e.what());
    }
    return out;
}

std::vector<PartSet> RepairSession::bench() const {
    return state_.bench.empty() ? std::vector<PartSet>{model_->all_parts()} : state_.bench;
}

// A task makes sense now when it is one of the tasks the bench allows: a disassembly of a
// piece before the replacements are in, an assembly of two pieces after, feasible now.
void RepairSession::check(const BenchTask& task, const std::string& file, const char* key) const {
    const Model& m = *model_;
    const std::string at = std::string("/") + key;
    const std::vector<PartSet> pieces = bench();
    const std::string on_bench = braced_list(m, pieces);
    if (task.mode == Mode::disassembly) {
        if (state_.replaced)
            throw InputError(file, at, fmt::format("{}: the replacements are in, only reassembly remains", task_label(m, task)));
        if (!on(pieces, task.moving | task.fixed))
            throw InputError(file, at, fmt::format("{}: {} is not a piece on the bench (the bench: {})", task_label(m, task),
                                                   m.braced(task.moving | task.fixed), on_bench));
    } else {
        if (!state_.replaced)
            throw InputError(file, at, fmt::format("{}: the replacements are not in yet, reassembly comes after them", task_label(m, task)));
        for (const PartSet* side : {&task.moving, &task.fixed})
            if (!on(pieces, *side))
                throw InputError(file, at, fmt::format("{}: {} is not a piece on the bench (the bench: {})", task_label(m, task),
                                                       m.braced(*side), on_bench));
    }
    const std::string why = compiled_->feasibility.explain(task.moving, task.fixed, task.mode);
    if (!why.empty()) throw InputError(file, at, fmt::format("{}: not a task now: {}", task_label(m, task), why));
}

// Whether the plan in force is still a best plan after the event (then it is kept): a task of
// "next" done under an additive criterion, the replacements done, or a failure, seizure or
// lost tool that touches none of its remaining tasks (ruling tasks out never makes a plan
// cheaper). With no plan, or one the time limit cut short, every event replans.
bool RepairSession::plan_stands(const RepairEvent& event) const {
    if (!outcome_.best || !outcome_.proven_optimal) return false;
    const RepairPlan& plan = outcome_.best->plan;
    if ((event.done || event.replacements_done) && !additive(setup_.criterion)) return false;
    if (event.done) {
        const std::vector<TaskStep>& list = event.done->mode == Mode::disassembly ? plan.disassembly : plan.reassembly;
        const std::vector<PartSet> pieces = bench();
        for (const TaskStep& s : list) {
            if (!same_split(*event.done, s, event.done->mode)) continue;
            // In "next": its inputs lie on the bench.
            return event.done->mode == Mode::disassembly ? on(pieces, s.node)
                                                         : on(pieces, s.details.moving) && on(pieces, s.details.fixed);
        }
        return false;
    }
    if (event.failed)
        for (const auto* list : {&plan.disassembly, &plan.reassembly})
            for (const TaskStep& s : *list)
                if (same_split(*event.failed, s, s.details.mode)) return false;
    for (std::size_t k : event.seized)
        for (const TaskStep& s : plan.disassembly)
            if (std::find(s.details.attachments.begin(), s.details.attachments.end(), k) != s.details.attachments.end()) return false;
    for (const std::string& tool : event.lost_tools)
        for (const auto* list : {&plan.disassembly, &plan.reassembly})
            for (const TaskStep& s : *list)
                if (uses_tool(s, tool)) return false;
    return true;
}

void RepairSession::check_event(const RepairEvent& event) const {
    const Model& m = *model_;
    const std::string file = event.file.empty() ? std::string("event") : event.file;
    if (event.done) check(*event.done, file, "done");
    if (event.failed) check(*event.failed, file, "failed");
    if (event.replacements_done) {
        if (state_.replaced) throw InputError(file, "/done", "the replacements are in already");
        if (!outcome_.best) throw InputError(file, "/done", "there is no plan to replace by: " + outcome_.no_plan);
        const RepairPlan& plan = outcome_.best->plan;
        if (!plan.disassembly.empty())
            throw InputError(file, "/done", fmt::format("the replacements cannot be in yet: {} disassembly task{} of the plan remain{}",
                                                         plan.disassembly.size(), plan.disassembly.size() == 1 ? "" : "s",
                                                         plan.disassembly.size() == 1 ? "s" : ""));
        std::vector<PartSet> planned;
        for (const Replacement& r : plan.replacements) planned.push_back(r.piece);
        std::vector<PartSet> given = event.replaced_pieces;
        auto order = [](const PartSet& a, const PartSet& b) { return a.lowest() < b.lowest(); };
        std::sort(planned.begin(), planned.end(), order);
        std::sort(given.begin(), given.end(), order);
        if (planned != given) {
            throw InputError(file, "/done/replacements", "the plan replaces " + braced_list(m, planned) + ", and only all of them together");
        }
    }
    std::optional<Resources> in_force = state_.resources ? state_.resources : model_->resources;
    if (!event.lost_tools.empty()) {
        if (!in_force)
            throw InputError(file, "/lost_tools",
                             "no resources are in force to lose a tool from: give the robot's resources (in the model or the "
                             "repair's \"resources\")");
        Resources now = *resources_now(model_->resources, state_);
        for (std::size_t k = 0; k < event.lost_tools.size(); ++k) {
            const std::string& tool = event.lost_tools[k];
            if (!now.tools.count(tool)) {
                const std::vector<std::string> have(now.tools.begin(), now.tools.end());
                const std::string list = fmt::format("{}", fmt::join(have, ", "));
                throw InputError(file, "/lost_tools/" + std::to_string(k),
                                 fmt::format("tool \"{}\" is not at hand{} (at hand: {})", tool, did_you_mean(tool, have),
                                             list.empty() ? std::string("none") : list));
            }
            now.tools.erase(tool);
        }
    }
}

void RepairSession::apply(const RepairEvent& event) {
    check_event(event);  // everything checked before anything changes

    RepairState next_state = state_;
    std::vector<PartSet> pieces = bench();
    if (event.done) {
        const BenchTask& t = *event.done;
        if (t.mode == Mode::disassembly) {
            auto it = std::find(pieces.begin(), pieces.end(), t.moving | t.fixed);
            const bool moving_first = t.moving.lowest() < t.fixed.lowest();
            *it = moving_first ? t.moving : t.fixed;
            pieces.insert(it + 1, moving_first ? t.fixed : t.moving);
        } else {
            auto first = std::find(pieces.begin(), pieces.end(), t.moving.lowest() < t.fixed.lowest() ? t.moving : t.fixed);
            const PartSet other = *first == t.moving ? t.fixed : t.moving;
            *first = t.moving | t.fixed;
            pieces.erase(std::find(pieces.begin(), pieces.end(), other));
        }
        next_state.bench = pieces;
    }
    if (event.replacements_done) {
        next_state.replaced = true;
        // A piece rebuilt from spares comes in as its single parts, which the reassembly joins.
        bool rebuilt = false;
        for (const Replacement& r : outcome_.best->plan.replacements) {
            if (r.kind != ReplacementKind::rebuilt_from_spares) continue;
            auto it = std::find(pieces.begin(), pieces.end(), r.piece);
            it = pieces.erase(it);
            r.piece.for_each([&](PartIndex p) { it = pieces.insert(it, PartSet::single(p)) + 1; });
            rebuilt = true;
        }
        if (rebuilt) next_state.bench = pieces;
    }
    // A failure, a seizure or a lost tool rules tasks out: the model is compiled again for
    // the new state, and the disassembly graph kept so far narrowed to it, not built again.
    bool recompile = false;
    if (event.failed) {
        next_state.failed.push_back({event.failed->moving, event.failed->fixed, event.failed->mode});
        recompile = true;
    }
    for (std::size_t k : event.seized)
        if (std::find(next_state.seized.begin(), next_state.seized.end(), k) == next_state.seized.end()) {
            next_state.seized.push_back(k);
            recompile = true;
        }
    for (const std::string& tool : event.lost_tools) {
        next_state.lost_tools.push_back(tool);
        recompile = true;
    }

    const bool stands = plan_stands(event);
    std::unique_ptr<Compiled> compiled = recompile ? compile(next_state) : nullptr;
    Compiled& c = compiled ? *compiled : *compiled_;
    std::shared_ptr<RepairDisassembly> kept = disassembly_;
    RepairOutcome outcome;
    try {
        if (compiled && kept) {
            const std::vector<FailedTask> failed(next_state.failed.begin() + static_cast<std::ptrdiff_t>(state_.failed.size()),
                                                 next_state.failed.end());
            kept->narrow(c.feasibility, ruled_out(compiled_->feasibility, c.feasibility, kept->graph.mode(), failed));
        }
        if (stands) {
            outcome = outcome_;
            RepairPlan& plan = outcome.best->plan;
            if (event.done) {
                std::vector<TaskStep>& list = event.done->mode == Mode::disassembly ? plan.disassembly : plan.reassembly;
                auto it = std::find_if(list.begin(), list.end(), [&](const TaskStep& s) { return same_split(*event.done, s, event.done->mode); });
                if (event.done->mode == Mode::disassembly) plan.removed.erase(plan.removed.begin() + (it - list.begin()));
                list.erase(it);
            }
            if (event.replacements_done) plan.replacements.clear();
            outcome.best->cost = evaluate(plan, setup_.criterion, c.costs);
        } else {
            outcome = replan(c, kept, next_state);
        }
    } catch (...) {
        // The graph kept may be narrowed to a state the session does not take: built again at
        // the next replan.
        if (compiled) disassembly_.reset();
        throw;
    }
    // Nothing below throws: the event is applied whole or not at all.
    state_ = std::move(next_state);
    if (compiled) compiled_ = std::move(compiled);
    disassembly_ = std::move(kept);
    outcome_ = std::move(outcome);
    replanned_ = !stands;
    ++events_;
}


NextTasks RepairSession::next() const {
    NextTasks out;
    if (!outcome_.best) return out;
    const RepairPlan& plan = outcome_.best->plan;
    const std::vector<PartSet> pieces = bench();
    if (!state_.replaced) {
        for (const TaskStep& s : plan.disassembly)
            if (on(pieces, s.node)) out.tasks.push_back(s);
        if (plan.disassembly.empty()) out.replacements = plan.replacements;
        return out;
    }
    for (const TaskStep& s : plan.reassembly)
        if (on(pieces, s.details.moving) && on(pieces, s.details.fixed)) out.tasks.push_back(s);
    return out;
}

bool RepairSession::complete() const { return state_.replaced && bench().size() == 1; }

}  // namespace aoplan
