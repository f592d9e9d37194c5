// aoplan-serve: the HTTP front end of `aoplan serve` (DESIGN §13, docs/SERVICE.md). Routes
// requests to the Service; nothing here plans or stores. Run by `aoplan serve` with its own
// arguments (serve_launcher.cpp), or directly as `aoplan-serve serve ...`.

#include <malloc.h>
#include <pthread.h>
#include <signal.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>
#include <fmt/format.h>
#include <httplib.h>

#include "aoplan/errors.hpp"
#include "aoplan/feasibility/graph_settings.hpp"
#include "serve_options.hpp"
#include "service.hpp"

namespace {

using aoplan::service::Reply;
using aoplan::service::Service;

// Bearer tokens compared in time independent of where they differ (and of which token
// matches), so that timing does not reveal a token's prefix.
class Tokens {
public:
    explicit Tokens(const std::string& file) {
        if (file.empty()) return;
        std::ifstream in(file);
        if (!in) throw aoplan::InputError(file, "", "cannot read the token file");
        for (std::string line; std::getline(in, line);) {
            while (!line.empty() && (line.back() == '\r' || line.back() == ' ' || line.back() == '\t')) line.pop_back();
            if (line.empty() || line[0] == '#') continue;
            tokens_.push_back(line);
        }
        if (tokens_.empty()) throw aoplan::InputError(file, "", "no token in the token file (one a line; # starts a comment)");
    }
    [[nodiscard]] bool required() const { return !tokens_.empty(); }
    [[nodiscard]] bool accepts(const std::string& header) const {
        static const std::string prefix = "Bearer ";
        const std::string given = header.compare(0, prefix.size(), prefix) == 0 ? header.substr(prefix.size()) : std::string();
        unsigned any = 0;
        for (const std::string& t : tokens_) any |= equal(given, t);
        return any != 0 && !given.empty();
    }

private:
    static unsigned equal(const std::string& a, const std::string& b) {
        // Over the longer of the two, so that the time depends on lengths only.
        const std::size_t n = std::max(a.size(), b.size());
        unsigned diff = a.size() == b.size() ? 0 : 1;
        for (std::size_t k = 0; k < n; ++k) {
            const unsigned char x = k < a.size() ? static_cast<unsigned char>(a[k]) : 0;
            const unsigned char y = k < b.size() ? static_cast<unsigned char>(b[k]) : 0;
            diff |= static_cast<unsigned>(x ^ y);
        }
        return diff == 0 ? 1 : 0;
    }
    std::vector<std::string> tokens_;
};

// The body moved into the response, not copied (set_content copies): an answer is 13 KB.
void send(httplib::Response& res, Reply reply) {
    res.status = reply.status;
    reply.body += '\n';
    res.body = std::move(reply.body);
    res.headers.erase("Content-Type");
    res.set_header("Content-Type", "application/json");
}

std::pair<std::string, int> host_port(const std::string& listen) {
    const auto colon = listen.rfind(':');
    if (colon == std::string::npos || colon + 1 == listen.size())
        throw aoplan::InputError("command line", "--listen", fmt::format("expected HOST:PORT, found \"{}\"", listen));
    std::string host = listen.substr(0, colon);
    if (host.size() > 1 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    const std::string port = listen.substr(colon + 1);
    if (port.find_first_not_of("0123456789") != std::string::npos || port.size() > 5 || std::stoi(port) > 65535)
        throw aoplan::InputError("command line", "--listen", fmt::format("expected a port from 0 to 65535, found \"{}\"", port));
    return {host, std::stoi(port)};
}

int serve(const ServeOptions& o) {
    const auto [host, port] = host_port(o.listen);
    const Tokens tokens(o.token_file);
    // Shutdown (SIGINT, SIGTERM) is taken by one thread, which stops the server: blocked here,
    // before any other thread starts, so that every thread inherits the mask.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
    signal(SIGPIPE, SIG_IGN);

    std::atomic<bool> stopping{false};
    // The commands' memory limit, the same default (4/5 of the machine): for each replan.
    const std::size_t memory_limit = aoplan::graph_settings(aoplan::SplitGenerator::fast, 0, 0, o.max_memory_mb, 1, nullptr).memory_limit;
    aoplan::ReplanLimits limits{o.time_limit, &stopping, memory_limit};
    std::unique_ptr<aoplan::service::Store> store;
    if (!o.state_dir.empty()) store = std::make_unique<aoplan::service::Store>(o.state_dir);
    Service service(std::move(store), limits);

    httplib::Server server;
    const std::size_t threads = o.threads;
    server.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
    server.set_payload_max_length(o.max_body_kib * 1024);
    // A slow client holds one connection, not the server: it is dropped after 5 s of silence.
    server.set_read_timeout(5, 0);
    server.set_write_timeout(5, 0);
    server.set_keep_alive_max_count(100000);
    // An idle kept-alive connection holds a worker, and shutdown waits for it: closed after 2 s.
    server.set_keep_alive_timeout(2);
    server.set_tcp_nodelay(true);
    server.set_pre_routing_handler([&tokens](const httplib::Request& req, httplib::Response& res) {
        if (tokens.required() && !tokens.accepts(req.get_header_value("Authorization"))) {
            res.set_header("WWW-Authenticate", "Bearer");
            send(res, aoplan::service::error_reply(401, "this server needs \"Authorization: Bearer TOKEN\" with a token of its --token-file"));
            return httplib::Server::HandlerResponse::Handled;
        }
        return httplib::Server::HandlerResponse::Unhandled;
    });
    server.set_error_handler([](const httplib::Request& req, httplib::Response& res) {
        if (!res.body.empty()) return;
        std::string message;
        if (res.status == 404) message = fmt::format("no such endpoint: {} {} (docs/SERVICE.md lists them)", req.method, req.path);
        else if (res.status == 413) message = "the request body is too large for this server (--max-body)";
        else if (res.status == 405) message = fmt::format("{} is not allowed on {}", req.method, req.path);
        else message = fmt::format("the request could not be served (HTTP {})", res.status);
        send(res, aoplan::service::error_reply(res.status, message));
    });
    server.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
        std::string what = "unknown error";
        try {
            std::rethrow_exception(ep);
        } catch (const std::bad_alloc&) {
            what = "out of memory";
        } catch (const std::exception& e) {
            what = e.what();
        } catch (...) {
        }
        send(res, aoplan::service::error_reply(500, "internal error: " + what));
    });

    server.Get("/v1/health", [&](const httplib::Request&, httplib::Response& res) { send(res, service.health()); });
    server.Post("/v1/models", [&](const httplib::Request& req, httplib::Response& res) { send(res, service.add_model(req.body)); });
    server.Get(R"(/v1/models/([^/]+))", [&](const httplib::Request& req, httplib::Response& res) { send(res, service.get_model(req.matches[1])); });
    server.Delete(R"(/v1/models/([^/]+))", [&](const httplib::Request& req, httplib::Response& res) { send(res, service.remove_model(req.matches[1])); });
    server.Post("/v1/repairs", [&](const httplib::Request& req, httplib::Response& res) { send(res, service.add_repair(req.body)); });
    server.Get("/v1/repairs", [&](const httplib::Request&, httplib::Response& res) { send(res, service.list_repairs()); });
    server.Get(R"(/v1/repairs/([^/]+))", [&](const httplib::Request& req, httplib::Response& res) { send(res, service.get_repair(req.matches[1])); });
    server.Delete(R"(/v1/repairs/([^/]+))", [&](const httplib::Request& req, httplib::Response& res) { send(res, service.remove_repair(req.matches[1])); });
    server.Post(R"(/v1/repairs/([^/]+)/events)", [&](const httplib::Request& req, httplib::Response& res) {
        send(res, service.add_event(req.matches[1], req.body));
    });

    const int bound = port == 0 ? server.bind_to_any_port(host) : (server.bind_to_port(host, port) ? port : -1);
    if (bound < 0) throw aoplan::InputError("command line", "--listen", fmt::format("cannot listen on {} (in use, or not an address of this machine)", o.listen));
    std::thread stopper([&] {
        int signal_number = 0;
        sigwait(&stop_signals, &signal_number);
        stopping = true;
        server.stop();
    });
    // Tests and scripts read the port from this line.
    std::cout << fmt::format("aoplan serve: listening on http://{}:{}/v1/ ({} repairs resumed)", host.find(':') == std::string::npos ? host : "[" + host + "]", bound,
                             service.repair_count())
              << std::endl;
    server.listen_after_bind();
    if (!stopping) {  // the server stopped by itself: wake the stopper
        pthread_kill(stopper.native_handle(), SIGTERM);
    }
    stopper.join();
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    // As many malloc arenas as cores, not glibc's eight a core: the server's 32 request threads
    // each took an arena of their own as they came to serve, and its resident memory grew in
    // steps of megabytes over a soak (11 MB to 18 MB over 300,000 events on 2 cores, flat at
    // 14 MB with one arena; docs/PERFORMANCE.md, "Service").
    mallopt(M_ARENA_MAX, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    CLI::App app{"aoplan-serve: the repair service of `aoplan serve`", "aoplan"};
    app.require_subcommand(1);
    app.failure_message([](const CLI::App*, const CLI::Error& e) { return fmt::format("error: {}\nRun with --help for more information.\n", e.what()); });
    const ServeCommand command = add_serve_options(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    }
    try {
        return serve(*command.options);
    } catch (const aoplan::InputError& e) {
        std::cerr << "error: " << e.what() << '\n';
        return 2;
    } catch (const aoplan::LimitExceeded& e) {  // Ctrl-C while the stored repairs are replayed
        std::cerr << "error: " << e.what() << '\n';
        return e.kind() == aoplan::LimitExceeded::Kind::interrupted ? 130 : 3;
    } catch (const std::exception& e) {  // out of memory replaying, say: a message, not a core dump
        std::cerr << "error: the service stopped: " << e.what() << '\n';
        return 1;
    }
}
