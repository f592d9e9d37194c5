// The import commands in `aoplan`: their options are parsed here, as any command's, and the work
// is done by `aoplan-import` beside this program, which links the importers (docs/DECISIONS.md,
// "The C++ package and start-up"). It is run with this process's own arguments, so that it
// parses the same command and its messages name the program as the user typed it.

#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "aoplan/errors.hpp"
#include "import_commands.hpp"

namespace {

// The helper's path: beside the running program (the build folder, or the installed bin/).
std::filesystem::path helper_path() {
    std::error_code ec;
    const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
    return (ec ? std::filesystem::path() : self.parent_path()) / "aoplan-import";
}

// Runs `aoplan-import` with this process's arguments; returns only when it cannot be run.
int hand_over(char** argv, const char* what) {
    const std::string helper = helper_path().string();
    // Nothing is buffered yet, but what the helper writes must come after anything that is.
    std::cout.flush();
    ::execv(helper.c_str(), argv);
    const int error = errno;
    std::cerr << "error: cannot run " << helper << " (" << std::strerror(error) << "), which carries out " << what
              << ": it belongs beside aoplan\n";
    return 2;  // as for bad usage (DESIGN §5): nothing was done
}

}  // namespace

std::function<int()> add_import_commands(CLI::App& app, char** argv) {
    const ImportCommands commands = add_import_options(app);
    return [commands, argv]() -> int {
        if (!*commands.matrices && !*commands.meshes) return -1;
        return hand_over(argv, "the import commands");
    };
}

// A report of a model with meshes is written by `aoplan-import`, which reads them; nothing of
// this process's work is lost, since only the model has been read so far.
ReportMeshReader report_mesh_reader(char** argv) {
    return [argv](const aoplan::Model& model, const std::string& model_file) -> std::vector<aoplan::ReportMesh> {
        for (const aoplan::Part& p : model.parts) {
            if (p.mesh.empty()) continue;
            // Standard input has been read: aoplan-import would find it empty.
            if (model_file == "-")
                throw aoplan::InputError("standard input", "",
                                         "the model names mesh files, which are read by aoplan-import: give the model as a "
                                         "file, or --no-3d for a report without the 3D view");
            std::exit(hand_over(argv, "reports with meshes"));
        }
        return {};
    };
}
