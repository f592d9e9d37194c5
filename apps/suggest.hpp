#pragma once
// Hints for a mistyped command line: the subcommand or option nearest to an unknown one.

#include <optional>
#include <string>

#include <CLI/CLI.hpp>

namespace aoplan::cli {

// The first word of argv that names no subcommand or option where it stands, as a message with
// the nearest names ("unknown command \"repalce\" (did you mean \"replace\"?)"), or none. Only
// asked once parsing has failed: CLI11 reports a missing required option before an unexpected
// one, so `replace m.json --prat M` would otherwise say "--part is required" and no more.
[[nodiscard]] std::optional<std::string> unknown_word(const CLI::App& app, int argc, const char* const* argv);

}  // namespace aoplan::cli
