#pragma once
// The import-matrices and import-meshes subcommands (DESIGN §10).

#include <functional>

#include <CLI/CLI.hpp>

// Registers both subcommands on `app`. The function returned, called after parsing, runs the
// one that was chosen and returns its exit status, or -1 when neither was. It throws
// aoplan::InputError for bad input, like the other commands.
std::function<int()> add_import_commands(CLI::App& app);
