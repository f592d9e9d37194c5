// The import commands' options, in both programs (import_commands.hpp).

#include "import_commands.hpp"

#include <memory>

ImportCommands add_import_options(CLI::App& app) {
    auto o = std::make_shared<ImportOptions>();

    auto* matrices = app.add_subcommand("import-matrices", "liaison and interference matrices (CSV) to a model");
    matrices->add_option("--liaisons", o->liaisons, "the liaison (contact) matrix")->required();
    matrices->add_option("--x", o->axes[0], "the interference matrix of axis x");
    matrices->add_option("--y", o->axes[1], "the interference matrix of axis y");
    matrices->add_option("--z", o->axes[2], "the interference matrix of axis z");
    matrices->add_option("--names", o->names, "part names, one a line (default: the header, else p0, p1, ...)");
    matrices->add_option("--convention", o->convention, "blocked (1 means collides) or free (1 means free)")
        ->required()
        ->check(CLI::IsMember({"blocked", "free"}));
    matrices->add_option("--name", o->name, "the model's name");
    matrices->add_option("-o,--output", o->output, "the model file to write (- for standard output)")->required();

    auto* meshes = app.add_subcommand("import-meshes", "part meshes in assembled pose to a model");
    meshes->add_option("MESHES", o->meshes, "a directory of meshes, or mesh files (one a part)")->required();
    meshes->add_option("--tolerance", o->tolerance, "contact distance (default: 0.2% of the model's size)")
        ->check(CLI::PositiveNumber);
    meshes->add_option("--directions", o->directions, "6 (the axes) or 26 (with the diagonals)")
        ->check(CLI::IsMember({6, 26}));
    meshes->add_option("--name", o->name, "the model's name (default: the folder's name)");
    meshes->add_option("--gravity", o->gravity, "the direction parts fall along, e.g. -y (written as the model's gravity)");
    meshes->add_option("--fixture", o->fixture, "the clamped part: a part id (the file name), or largest (the largest bounding box)");
    meshes->add_option("-o,--output", o->output, "the model file to write (- for standard output)")->required();

    return {o, matrices, meshes};
}
