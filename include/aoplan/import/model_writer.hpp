#pragma once
// A Model as a model file (DESIGN §2): what the importers write. The text loads back with
// load_model/parse_model into the same model (and so `aoplan check` accepts it). Keys are
// written in the order of DESIGN §2; optional parts that hold their defaults are left out.

#include <ostream>
#include <string>

#include <nlohmann/json.hpp>

#include "aoplan/model/model.hpp"

namespace aoplan::import {

[[nodiscard]] nlohmann::ordered_json model_to_json(const Model& model);

// The JSON text, one contact, blocking entry or part per line so that diffs stay readable.
[[nodiscard]] std::string model_text(const Model& model);

}  // namespace aoplan::import
