#pragma once
// `aoplan serve` (DESIGN §13, docs/SERVICE.md), in two programs as the import commands are
// (docs/DECISIONS.md, "The service"): `aoplan` knows its options, for --help and checking, and
// runs `aoplan-serve`, which links the HTTP library and SQLite, to serve.

#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

struct ServeOptions {
    std::string listen = "127.0.0.1:8080";
    std::string state_dir;
    std::string token_file;
    double time_limit = 10;              // seconds one replan may take
    double max_memory_mb = 0;            // megabytes one replan's graphs may take; 0: 4/5 of the machine's
    std::size_t max_body_kib = 16384;    // requests past this are refused (413)
    std::size_t threads = 32;            // connections served at once (each holds a thread)
};

struct ServeCommand {
    std::shared_ptr<ServeOptions> options;  // filled in by parsing
    CLI::App* serve = nullptr;
};

// Registers the subcommand and its options on `app`.
ServeCommand add_serve_options(CLI::App& app);

// Registers the subcommand on `app`; the function returned, called after parsing, runs
// `aoplan-serve` beside this program with the same arguments when `serve` was chosen (and
// returns only if that fails, with status 2), else returns -1. `argv` must outlive it.
std::function<int()> add_serve_command(CLI::App& app, char** argv);
