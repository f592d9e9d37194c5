#pragma once
// Reading model and resources files (DESIGN §2). Every problem throws InputError naming the
// file and the place: a JSON pointer, or line:column for a syntax error.

#include <string>

#include "aoplan/model/model.hpp"

namespace aoplan {

// "standard input" for the path "-", else the path: how messages name an input. Every loader
// reads standard input for "-", within the same 256 MiB bound as a file.
[[nodiscard]] std::string input_name(const std::string& path);

[[nodiscard]] Model load_model(const std::string& path);
// `file` is only used in messages.
[[nodiscard]] Model parse_model(const std::string& text, const std::string& file);

[[nodiscard]] Resources load_resources(const std::string& path);
[[nodiscard]] Resources parse_resources(const std::string& text, const std::string& file);

}  // namespace aoplan
