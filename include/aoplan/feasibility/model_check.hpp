#pragma once
// Things in a valid model that are probably not what its author meant: an annotation that can
// never apply, a spare module that cannot exist, a product whose parts do not hold together.

#include <string>
#include <vector>

#include "aoplan/feasibility/feasibility.hpp"

namespace aoplan {

struct Warning {
    std::string place;  // JSON pointer
    std::string message;
};

[[nodiscard]] std::vector<Warning> model_warnings(const Feasibility& feasibility);

}  // namespace aoplan
