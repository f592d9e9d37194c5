#include "serve_options.hpp"

ServeCommand add_serve_options(CLI::App& app) {
    auto o = std::make_shared<ServeOptions>();
    auto* serve = app.add_subcommand("serve", "a repair service over HTTP and JSON (docs/SERVICE.md)");
    serve->add_option("--listen", o->listen, "HOST:PORT to listen on (default 127.0.0.1:8080: this machine only; port 0: any free port)");
    serve->add_option("--state-dir", o->state_dir,
                      "keep models, repairs and every event in DIR/aoplan-serve.sqlite, on disk before each answer, and resume them on start");
    serve->add_option("--token-file", o->token_file, "every request needs \"Authorization: Bearer TOKEN\", a token of this file (one a line)");
    serve->add_option("--time-limit", o->time_limit, "seconds one replan may take (default 10; 0: no limit)")->check(CLI::NonNegativeNumber);
    serve->add_option("--max-memory", o->max_memory_mb, "megabytes the graphs of one replan may take, as the commands' --max-memory (default: 4/5 of the machine's)")
        ->check(CLI::NonNegativeNumber);
    serve->add_option("--max-body", o->max_body_kib, "KiB a request body may have (default 16384, at most 524288: SQLite stores up to 1e9 bytes a row)")->check(CLI::Range(1, 1 << 19));
    serve->add_option("--threads", o->threads, "connections served at once (default 32): an open connection holds one, for at most 2 s idle between requests and 5 s silent within one")->check(CLI::Range(1, 256));
    return {o, serve};
}
