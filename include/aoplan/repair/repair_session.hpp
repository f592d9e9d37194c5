#pragma once
// A repair in progress, kept warm for a controller in the loop (DESIGN §13, docs/SERVICE.md):
// the model compiled once, where the work stands (a RepairState, the same that `replan --state`
// reads), and the best plan from there. Its JSON (what a client sends and is sent) is
// io/session_json.hpp. Events (a task done, a task failed, attachments found
// seized, tools lost) are checked against the state as it stands and refused with an
// InputError, the state unchanged, when they make no sense now. An event that leaves the plan
// standing keeps it (microseconds); any other replans from the bench as it lies. The
// disassembly graph (RepairDisassembly: it depends on the faulty parts, not on the bench) is
// kept from one replan to the next: a failure, seizure or lost tool, which only ever rules
// tasks out, compiles the model again for the new state and narrows the graph kept to it
// (AndOrGraph::narrow) rather than building it again; the search for the best plan then runs
// afresh on it, expanding only the nodes no earlier replan reached, with the lower bounds by
// node that earlier searches worked out kept with the graph (RepairDisassembly;
// docs/PERFORMANCE.md, "Service"). The start expands the graph a little past what its plan
// needs, so that a replan after an event that makes the plan somewhat dearer expands nothing.
// The reassembly graphs are built per replan.

#include <atomic>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aoplan/feasibility/feasibility.hpp"
#include "aoplan/model/model.hpp"
#include "aoplan/plans/cost_model.hpp"
#include "aoplan/repair/repair_ranker.hpp"
#include "aoplan/repair/repair_state.hpp"

namespace aoplan {

// What a repair is asked for: `replace --part ... [--modules] [--resources R] --best --criterion C`.
struct RepairSetup {
    PartSet faulty;
    Criterion criterion = Criterion::time;
    bool use_modules = false;
    std::optional<Resources> resources;  // the robot's resources; none: the model's own
};

// A task as a client names it: the two sides (either may be the moving one) and the mode.
struct BenchTask {
    PartSet moving;
    PartSet fixed;
    Mode mode = Mode::disassembly;
};

// One thing that happened at the bench: a task or the replacements done, or a task that
// failed, with the attachments found seized and the tools lost meanwhile.
struct RepairEvent {
    std::string file;  // where it was read from, for messages ("request body")
    std::optional<BenchTask> done;
    bool replacements_done = false;
    std::vector<PartSet> replaced_pieces;  // with replacements_done: the pieces replaced
    std::optional<BenchTask> failed;
    std::vector<std::size_t> seized;  // attachment indices
    std::vector<std::string> lost_tools;
};

// How long one replan may take and how much memory, and a flag that stops it from outside (a
// server shutting down).
struct ReplanLimits {
    double time_limit = 0;  // seconds; 0: none
    const std::atomic<bool>* stop = nullptr;
    std::size_t memory_limit = 0;  // bytes the graphs of one replan may take; 0: none
};

// The best plan from where the work stands, or why there is none (the CLI's message).
struct RepairOutcome {
    std::optional<RankedPlan> best;
    bool proven_optimal = true;
    std::string no_plan;
};

struct NextTasks {
    std::vector<TaskStep> tasks;
    std::vector<Replacement> replacements;  // the replacements, when they are next
};

class RepairSession {
public:
    // The model is shared: a service keeps one for all the repairs of a product.
    RepairSession(std::shared_ptr<const Model> model, RepairSetup setup, ReplanLimits limits = {});
    ~RepairSession();
    RepairSession(const RepairSession&) = delete;
    RepairSession& operator=(const RepairSession&) = delete;

    // Applies the event, or throws InputError (the session unchanged) when it makes no sense now.
    void apply(const RepairEvent& event);
    // Throws the InputError apply() would, changing nothing: apply() throws none for an event
    // this lets through (a service stores the event while it is applied).
    void check_event(const RepairEvent& event) const;
    // Whether apply() would keep the plan in force (microseconds) rather than replan; asks
    // nothing of the event, which apply() may still refuse.
    [[nodiscard]] bool keeps_plan(const RepairEvent& event) const { return plan_stands(event); }

    // The limits of the replans to come (the service replays stored events without a time
    // limit, so that they make the plans the answers gave, then sets its own).
    void set_limits(ReplanLimits limits) { limits_ = limits; }

    [[nodiscard]] const Model& model() const { return *model_; }
    [[nodiscard]] const RepairSetup& setup() const { return setup_; }
    [[nodiscard]] const RepairState& state() const { return state_; }
    [[nodiscard]] const RepairOutcome& outcome() const { return outcome_; }
    [[nodiscard]] std::size_t events() const { return events_; }
    // Whether the last event replanned (false: it kept the plan).
    [[nodiscard]] bool replanned() const { return replanned_; }
    // The plan's tasks that can start now: disassembly tasks of bench pieces, then the
    // replacements once the disassembly is done, then reassembly tasks of two bench pieces.
    [[nodiscard]] NextTasks next() const;
    // The replacements are in and the product is whole again.
    [[nodiscard]] bool complete() const;

private:
    struct Compiled;

    [[nodiscard]] std::vector<PartSet> bench() const;  // the untouched product as one piece
    void check(const BenchTask& task, const std::string& file, const char* key) const;
    [[nodiscard]] bool plan_stands(const RepairEvent& event) const;
    // `kept`: the disassembly graph of the repair on `compiled` (made if null or not of it);
    // `look_ahead`: rank_repair_plans's.
    [[nodiscard]] RepairOutcome replan(Compiled& compiled, std::shared_ptr<RepairDisassembly>& kept, const RepairState& state,
                                       double look_ahead = 0) const;
    [[nodiscard]] std::unique_ptr<Compiled> compile(const RepairState& state) const;

    std::shared_ptr<const Model> model_;
    RepairSetup setup_;
    ReplanLimits limits_;
    RepairState state_;
    std::unique_ptr<Compiled> compiled_;
    // The disassembly graph on compiled_'s feasibility, kept between replans (null until the
    // first, or after an event that failed midway).
    std::shared_ptr<RepairDisassembly> disassembly_;
    RepairOutcome outcome_;
    std::size_t events_ = 0;
    bool replanned_ = true;
};

}  // namespace aoplan
