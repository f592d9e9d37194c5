#pragma once
// How AND/OR graphs are built: which split generator, and the limits a build must stay within
// (nodes, wall-clock time, an interruption asked for from outside). Graphs read these from the
// Feasibility they are built on, so every search of a command (full plans, repair,
// replanning) builds under the same settings. Exceeding a limit throws LimitExceeded.

#include <atomic>
#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <string>

#include "aoplan/deadline.hpp"

namespace aoplan {

// How the splits of a node are generated. All give the same splits (as sets); `fast` does work
// proportional to the splits produced, the others are references (DESIGN §7).
enum class SplitGenerator {
    naive,      // every union of pieces holding the lowest one, both sides tested
    connected,  // the half holding the lowest part grown as a connected set, the other half tested
    fast,       // only halves whose complement stays connected are grown (MinCutBranch-style)
};

// "naive", "connected" or "fast"; nothing for any other name.
[[nodiscard]] std::optional<SplitGenerator> parse_split_generator(const std::string& name);

// How far a build has got.
struct BuildProgress {
    std::size_t nodes = 0;
    std::size_t hyperarcs = 0;
    double seconds = 0;
    // Work past building (counting repair plans over benches): what it is and how far it got.
    std::string work;
};

// When a build must stop: a deadline, and a flag set from outside (a signal handler in the
// command line). The library only reads the flag; it owns no global state.
class TerminationCondition {
public:
    TerminationCondition() = default;
    TerminationCondition(Deadline deadline, const std::atomic<bool>* interrupted)
        : deadline_(deadline), interrupted_(interrupted) {}
    [[nodiscard]] bool interrupted() const { return interrupted_ && interrupted_->load(std::memory_order_relaxed); }
    [[nodiscard]] bool out_of_time() const { return deadline_.passed(); }
    [[nodiscard]] bool has_deadline() const { return deadline_.set(); }

private:
    Deadline deadline_;
    const std::atomic<bool>* interrupted_ = nullptr;
};

struct GraphSettings {
    SplitGenerator generator = SplitGenerator::fast;
    // Threads that count the full graph (count_full_graph) and a repair's benches
    // (ReplacePart::count); the counts are the same whatever the number. Graphs that are built
    // and searches run on the calling thread.
    std::size_t threads = 1;
    std::size_t max_nodes = 0;  // 0: no limit
    TerminationCondition stop;
    double time_limit = 0;      // seconds, for messages only (the deadline is in `stop`)
    // Bytes the build may use (0: no limit). Checked against an estimate before a full build
    // (see graph_counter.hpp) and against the nodes built while it runs.
    std::size_t memory_limit = 0;
    // Called about every 1/4 s of building, with how far it got (for a progress line).
    std::function<void(const BuildProgress&)> progress;
};

// The settings a front end's options ask for: `max_nodes` and `time_limit` 0 for no limit,
// `max_memory_mb` 0 for four fifths of the machine's memory, `threads` 0 for every core. The
// time limit starts now. `interrupted` (may be null) is the front end's Ctrl-C flag, which must
// outlive the settings.
[[nodiscard]] GraphSettings graph_settings(SplitGenerator generator, std::size_t max_nodes, double time_limit,
                                           double max_memory_mb, std::size_t threads, const std::atomic<bool>* interrupted);

// Work past building (listing plans one by one) stops at the first interruption or at the
// deadline like a build, throwing LimitExceeded that says how many plans were listed.
void stop_listing_at_limits(const GraphSettings& settings, std::size_t listed);

}  // namespace aoplan
