#include "aoplan/repair/repair_state.hpp"

#include "aoplan/errors.hpp"

namespace aoplan {

Model model_now(const Model& model, const RepairState& state) {
    Model now = model;
    for (std::size_t k : state.seized) now.attachments[k].seized = true;
    return now;
}

std::optional<Resources> resources_now(const std::optional<Resources>& in_force, const RepairState& state) {
    std::optional<Resources> r = state.resources ? state.resources : in_force;
    if (!state.lost_tools.empty()) {
        if (!r)
            throw InputError(state.file, "/lost_tools",
                             "no resources are in force to lose a tool from: give the robot's resources (in the model, "
                             "--resources or the state's \"resources\")");
        for (const std::string& t : state.lost_tools) r->tools.erase(t);
    }
    return r;
}

void forbid_failed(Feasibility& feasibility, const RepairState& state) {
    for (const FailedTask& t : state.failed) feasibility.forbid(t.first, t.second, t.mode);
}

RepairRequest request_from(const RepairState& state, PartSet extra_spares, bool use_modules) {
    RepairRequest r;
    r.faulty = state.faulty;
    r.extra_spares = std::move(extra_spares);
    r.use_modules = use_modules;
    r.bench = state.bench;
    r.replaced = state.replaced;
    return r;
}

}  // namespace aoplan
