#pragma once
// A repair in progress as JSON (docs/SERVICE.md): what a client sends (setups and events, read
// with messages that name `file`, e.g. "request body", and a JSON pointer, as the model and state
// loaders do) and what it is sent (the repair: its state, its best plan, what can start now).

#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "aoplan/io/jsonl_writer.hpp"
#include "aoplan/repair/repair_session.hpp"

namespace aoplan {

// The text of a request: repeated keys refused, syntax errors
// with line and column.
[[nodiscard]] nlohmann::json parse_request(const std::string& text, const std::string& file);
// {"faulty": [ids] or id, "criterion": ..., "modules": bool, "resources": {...}}; a "model" key
// (which model: the caller's business) is let through.
[[nodiscard]] RepairSetup parse_setup(const nlohmann::json& doc, const std::string& file, const Model& model);
// {"done": TASK} or {"done": {"replacements": [...]}} or {"failed": TASK, "seized": [...],
// "lost_tools": [...]} (each of the three optional, at least one). TASK: {"moving": [...],
// "fixed": [...], "mode": ...}, the shape of a plan's task, whose other keys are accepted.
[[nodiscard]] RepairEvent parse_event(const nlohmann::json& doc, const std::string& file, const Model& model);
// A setup or event as text again (what a journal stores).
[[nodiscard]] nlohmann::json to_json(const Model& model, const RepairSetup& setup);
[[nodiscard]] nlohmann::json to_json(const Model& model, const RepairEvent& event);
// A state in the shape of schemas/state.schema.json, which `aoplan replan --state` reads.
[[nodiscard]] nlohmann::json to_json(const Model& model, const RepairState& state);

// The whole repair: its state, the best plan with the keys of `replan --best --json` ("plan": null
// and "reason", the CLI's message, when there is none), the tasks that can start now ("next").
[[nodiscard]] nlohmann::json to_json(const RepairSession& session);

// The same document as text, for a service that answers every event with it: byte for byte
// `to_json(session)` with "id" and "model" set, dumped, but written straight into a string (no
// JSON tree), and each task's text kept from one answer to the next while the task stays in the
// plan (a plan that stands loses one task an event; most of the answer is its tasks). One writer
// follows one session; the text of a task depends on nothing but the task and the model, so a
// task kept is written as before whatever happened in between.
class RepairAnswerWriter {
public:
    // Keeps a reference to the writer, of the session's model, which must outlive it.
    explicit RepairAnswerWriter(const JsonlWriter& writer) : writer_(writer) {}

    [[nodiscard]] std::string write(const RepairSession& session, std::string_view id, std::string_view model_id);

private:
    struct KeptTask {
        TaskStep step;
        std::string text;
    };
    // kept_ becomes the plan's tasks in plan order, disassembly first, with the texts it had
    // kept for them reused and the others written.
    void keep_plan_tasks(const RepairPlan& plan);
    void append_task(std::string& out, const TaskStep& step) const;  // its kept text, if any
    void append_kept(std::string& out, std::size_t from, std::size_t to) const;  // comma separated
    void append_cost(std::string& out, const PlanCost& cost) const;
    void append_state(std::string& out, const Model& model, const RepairState& state) const;

    const JsonlWriter& writer_;
    std::vector<KeptTask> kept_;
    std::size_t last_size_ = 0;  // of the last answer: reserved for the next
};

}  // namespace aoplan
