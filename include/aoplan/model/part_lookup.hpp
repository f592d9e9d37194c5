#pragma once
// Parts named by a person (a command-line option, a Python argument): the part, or InputError
// naming where the name came from, with the nearest ids or the model's parts as a hint.

#include <string>

#include "aoplan/model/model.hpp"

namespace aoplan {

// `file` and `place` are the InputError's: "command line" and "--part" for the CLI.
[[nodiscard]] PartIndex part_named(const Model& model, const std::string& id, const std::string& file,
                                   const std::string& place);

}  // namespace aoplan
