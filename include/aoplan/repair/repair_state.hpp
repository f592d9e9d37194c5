#pragma once
// Where a repair stands, for replanning when execution deviates from the plan (the paper's
// motivation): the pieces on the bench, the faulty parts, whether the replacements are in, and
// what changed: attachments that turned out seized, tools or resources lost, tasks that failed.

#include <optional>
#include <string>
#include <vector>

#include "aoplan/model/model.hpp"
#include "aoplan/repair/replace_part.hpp"

namespace aoplan {

struct FailedTask {
    PartSet first;
    PartSet second;
    Mode mode = Mode::disassembly;
};

struct RepairState {
    std::string file;  // where it was read from, for messages
    PartSet faulty;
    std::vector<PartSet> bench;  // empty: the untouched product
    bool replaced = false;
    std::vector<std::size_t> seized;  // attachments that cannot be released now
    std::vector<std::string> lost_tools;
    std::optional<Resources> resources;  // the resources now, replacing those in force
    std::vector<FailedTask> failed;
};

// Read from a state file by io/state_loader.hpp.
// The model as it is now: seized attachments marked so (they cannot be released).
[[nodiscard]] Model model_now(const Model& model, const RepairState& state);
// The resources in force now: the state's own, else `in_force`, less the lost tools. Losing a
// tool needs resources to lose it from (InputError otherwise).
[[nodiscard]] std::optional<Resources> resources_now(const std::optional<Resources>& in_force, const RepairState& state);
// Marks the failed tasks as not to be retried.
void forbid_failed(Feasibility& feasibility, const RepairState& state);
// The repair request that continues from the state.
[[nodiscard]] RepairRequest request_from(const RepairState& state, PartSet extra_spares, bool use_modules);

}  // namespace aoplan
