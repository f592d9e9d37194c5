// `aoplan serve` runs `aoplan-serve` beside this program with this process's own arguments, as
// the import commands run `aoplan-import` (apps/import_launcher.cpp): the plain tool then loads
// neither the HTTP library nor SQLite.

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <system_error>

#include "serve_options.hpp"

std::function<int()> add_serve_command(CLI::App& app, char** argv) {
    const ServeCommand command = add_serve_options(app);
    return [command, argv]() -> int {
        if (!*command.serve) return -1;
        std::error_code ec;
        const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
        const std::string helper = ((ec ? std::filesystem::path() : self.parent_path()) / "aoplan-serve").string();
        std::cout.flush();
        ::execv(helper.c_str(), argv);
        const int error = errno;
        std::cerr << "error: cannot run " << helper << " (" << std::strerror(error)
                  << "), which serves `aoplan serve`: it belongs beside aoplan\n";
        return 2;
    };
}
