#pragma once
// Reading model and resources files (DESIGN §2). Every problem throws InputError naming the
// file and the place: a JSON pointer, or line:column for a syntax error.

#include <string>

#include "aoplan/model.hpp"

namespace aoplan {

[[nodiscard]] Model load_model(const std::string& path);
// `file` is only used in messages.
[[nodiscard]] Model parse_model(const std::string& text, const std::string& file);

[[nodiscard]] Resources load_resources(const std::string& path);
[[nodiscard]] Resources parse_resources(const std::string& text, const std::string& file);

}  // namespace aoplan
