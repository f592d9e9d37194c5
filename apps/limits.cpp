#include "limits.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>

#include <fmt/format.h>
#include <unistd.h>

namespace aoplan::cli {
namespace {

// The one piece of global state, in the application: what the signal handler sets.
std::atomic<bool> interrupted{false};
bool progress_drawn = false;

extern "C" void on_interrupt(int) {
    if (interrupted.load()) {
        std::signal(SIGINT, SIG_DFL);
        std::raise(SIGINT);
        return;
    }
    interrupted.store(true);
}

}  // namespace

void catch_interrupts() { std::signal(SIGINT, on_interrupt); }

GraphSettings graph_settings(const std::string& generator, std::size_t max_nodes, double time_limit, double max_memory_mb,
                             std::size_t threads) {
    GraphSettings s = aoplan::graph_settings(parse_split_generator(generator).value_or(SplitGenerator::fast), max_nodes,
                                             time_limit, max_memory_mb, threads, &interrupted);
    if (::isatty(STDERR_FILENO)) {
        s.progress = [](const BuildProgress& p) {
            if (p.work.empty())
                std::cerr << fmt::format("\r\033[Kbuilding the graph: {} nodes, {} hyperarcs, {:.1f} s", p.nodes, p.hyperarcs,
                                         p.seconds);
            else
                std::cerr << fmt::format("\r\033[K{}, {:.1f} s", p.work, p.seconds);
            std::cerr << std::flush;
            progress_drawn = true;
        };
    }
    return s;
}

void end_progress() {
    if (!progress_drawn) return;
    std::cerr << "\r\033[K" << std::flush;
    progress_drawn = false;
}

std::string describe(const LimitExceeded& e) {
    std::string help;
    switch (e.kind()) {
        case LimitExceeded::Kind::nodes: help = "raise --max-nodes (0 for no limit), or simplify the model"; break;
        case LimitExceeded::Kind::time: help = "raise --time-limit (0 for no limit)"; break;
        case LimitExceeded::Kind::memory:
            help = "raise --max-memory if the machine has more; listing plans (`replace` without --count, `plan --limit N`) "
                   "needs only part of the graph";
            break;
        case LimitExceeded::Kind::interrupted: help = "stopped at your request"; break;
    }
    return fmt::format("{}: {}\n", e.what(), help);
}

}  // namespace aoplan::cli
