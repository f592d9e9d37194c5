#include "limits.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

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

std::size_t physical_memory() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page = ::sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || page <= 0) return 0;
    return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page);
}

}  // namespace

void catch_interrupts() { std::signal(SIGINT, on_interrupt); }

GraphSettings graph_settings(const std::string& generator, std::size_t max_nodes, double time_limit, double max_memory_mb,
                             std::size_t threads) {
    GraphSettings s;
    s.threads = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    s.generator = generator == "naive" ? SplitGenerator::naive
                  : generator == "connected" ? SplitGenerator::connected
                                              : SplitGenerator::fast;
    s.max_nodes = max_nodes;
    s.time_limit = time_limit;
    s.stop = TerminationCondition(time_limit > 0 ? Deadline(std::chrono::duration<double>(time_limit)) : Deadline(),
                                  &interrupted);
    s.memory_limit = max_memory_mb > 0 ? static_cast<std::size_t>(max_memory_mb * 1024 * 1024)
                                       : physical_memory() / 10 * 8;  // leave a fifth to the rest of the machine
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
