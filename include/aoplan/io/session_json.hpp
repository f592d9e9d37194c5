#pragma once
// A repair in progress as JSON (docs/SERVICE.md): what a client sends (setups and events, read
// with messages that name `file`, e.g. "request body", and a JSON pointer, as the model and state
// loaders do) and what it is sent (the repair: its state, its best plan, what can start now).

#include <string>

#include <nlohmann/json.hpp>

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

}  // namespace aoplan
