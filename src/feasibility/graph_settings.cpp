#include "aoplan/feasibility/graph_settings.hpp"

#include <algorithm>
#include <thread>

#include <fmt/format.h>
#include <unistd.h>

#include "aoplan/errors.hpp"

namespace aoplan {
namespace {

std::size_t physical_memory() {
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long page = ::sysconf(_SC_PAGE_SIZE);
    if (pages <= 0 || page <= 0) return 0;
    return static_cast<std::size_t>(pages) * static_cast<std::size_t>(page);
}

}  // namespace

std::optional<SplitGenerator> parse_split_generator(const std::string& name) {
    if (name == "fast") return SplitGenerator::fast;
    if (name == "connected") return SplitGenerator::connected;
    if (name == "naive") return SplitGenerator::naive;
    return std::nullopt;
}

GraphSettings graph_settings(SplitGenerator generator, std::size_t max_nodes, double time_limit, double max_memory_mb,
                             std::size_t threads, const std::atomic<bool>* interrupted) {
    GraphSettings s;
    s.threads = threads != 0 ? threads : std::max(1u, std::thread::hardware_concurrency());
    s.generator = generator;
    s.max_nodes = max_nodes;
    s.time_limit = time_limit;
    s.stop = TerminationCondition(time_limit > 0 ? Deadline(std::chrono::duration<double>(time_limit)) : Deadline(),
                                  interrupted);
    s.memory_limit = max_memory_mb > 0 ? static_cast<std::size_t>(max_memory_mb * 1024 * 1024)
                                       : physical_memory() / 10 * 8;  // leave a fifth to the rest of the machine
    return s;
}

void stop_listing_at_limits(const GraphSettings& settings, std::size_t listed) {
    auto plans = [&] { return fmt::format("{} plan{}", listed, listed == 1 ? "" : "s"); };
    if (settings.stop.interrupted())
        throw LimitExceeded(LimitExceeded::Kind::interrupted, "interrupted after " + plans(), 0, 0, 0);
    if (settings.stop.out_of_time())
        throw LimitExceeded(LimitExceeded::Kind::time, "the time limit was reached after " + plans(), 0, 0, settings.time_limit);
}

}  // namespace aoplan
