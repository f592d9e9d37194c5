#pragma once
// Reading a repair state file (DESIGN §5, docs/REPAIR.md) against its model, with the loaders'
// errors: file, JSON pointer, message.

#include <string>

#include "aoplan/model/model.hpp"
#include "aoplan/repair/repair_state.hpp"

namespace aoplan {

[[nodiscard]] RepairState load_state(const std::string& path, const Model& model);
[[nodiscard]] RepairState parse_state(const std::string& text, const std::string& file, const Model& model);

}  // namespace aoplan
