#pragma once
// The import-matrices and import-meshes subcommands (DESIGN §10), in two programs
// (docs/DECISIONS.md, "The C++ package and start-up"): both define the options
// (import_options.cpp); `aoplan-import` carries the commands out (import_commands.cpp), while
// `aoplan`, which does not link the importers, runs `aoplan-import` to do so
// (import_launcher.cpp).

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "aoplan/model/model.hpp"
#include "aoplan/report/report_writer.hpp"

struct ImportOptions {
    std::string liaisons;
    std::string axes[3];
    std::string names;
    std::string convention;
    std::vector<std::string> meshes;
    double tolerance = 0;
    int directions = 6;
    std::string name;
    std::string gravity;
    std::string fixture;
    std::string output;
};

struct ImportCommands {
    std::shared_ptr<ImportOptions> options;  // filled in by parsing
    CLI::App* matrices = nullptr;
    CLI::App* meshes = nullptr;
};

// Registers both subcommands and their options on `app`.
ImportCommands add_import_options(CLI::App& app);

// Registers both subcommands on `app`. The function returned, called after parsing, runs the
// one that was chosen and returns its exit status, or -1 when neither was. It throws
// aoplan::InputError for bad input, like the other commands. `argv`, the program's arguments,
// must outlive it: `aoplan` hands them on to `aoplan-import`.
std::function<int()> add_import_commands(CLI::App& app, char** argv);

// The parts' meshes for `aoplan report`, in the assembled pose (each posed by a config.json
// beside it, as import-meshes does), from the model's `mesh` keys (relative to the model file);
// none when some part has no mesh. `aoplan-import` reads them; `aoplan`, which cannot, hands the
// whole command over to `aoplan-import` (with `argv`, as for the import commands) when the model
// names meshes, and returns none otherwise. Throws InputError for an unreadable mesh.
using ReportMeshReader = std::function<std::vector<aoplan::ReportMesh>(const aoplan::Model&, const std::string& model_file)>;
ReportMeshReader report_mesh_reader(char** argv);
