#include "aoplan/feasibility/model_check.hpp"

#include <fmt/format.h>

namespace aoplan {

std::vector<Warning> model_warnings(const Feasibility& feasibility) {
    const Model& model = feasibility.model();
    std::vector<Warning> out;
    if (!feasibility.connected(model.all_parts()))
        out.push_back({"/contacts", "the connection graph is not connected: the product does not hold together, and "
                                    "only splits into connected halves are tasks"});
    if (const PartSet falls = feasibility.falling(model.all_parts()); !falls.empty())
        out.push_back({"/gravity", fmt::format("the assembled product is not stable: {} would fall out of it{}; plans "
                                               "start from it all the same",
                                               model.braced(falls),
                                               model.fixture ? " (on the fixture " + model.parts[*model.fixture].id + ")"
                                                             : "")});
    for (const TaskAnnotation& t : model.tasks) {
        for (const PartSet* side : {&t.first, &t.second})
            if (!feasibility.admissible(*side))
                out.push_back({t.place + "/split",
                               fmt::format("{} is not a subassembly ({}), so this split is never a task",
                                           model.braced(*side),
                                           !feasibility.connected(*side) ? "not connected"
                                           : feasibility.unstable(*side)  ? "listed unstable"
                                                                          : "it would fall apart under gravity")});
    }
    for (std::size_t k = 0; k < model.spare_modules.size(); ++k)
        if (!feasibility.admissible(model.spare_modules[k]))
            out.push_back({fmt::format("/spare_modules/{}", k),
                           fmt::format("{} is not a subassembly, so this module can never be fitted",
                                       model.braced(model.spare_modules[k]))});
    return out;
}

}  // namespace aoplan
