#pragma once
// The command line's side of graph limits: the Ctrl-C flag (set by a SIGINT handler, read by
// the library through a TerminationCondition), a progress line on stderr, the memory the
// machine has, and the messages for LimitExceeded.

#include <string>

#include "aoplan/errors.hpp"
#include "aoplan/feasibility/graph_settings.hpp"

namespace aoplan::cli {

// Installs the SIGINT handler (the first Ctrl-C asks the search to stop; a second one kills).
void catch_interrupts();

// Settings for graph building from the command line's options. `time_limit` and `max_nodes`
// are 0 for none; `threads` 0 for every core.
[[nodiscard]] GraphSettings graph_settings(const std::string& generator, std::size_t max_nodes, double time_limit,
                                           double max_memory_mb, std::size_t threads);

// Clears the progress line, if one was drawn.
void end_progress();

// The message for a limit: how far it got and what would help.
[[nodiscard]] std::string describe(const LimitExceeded& e);

}  // namespace aoplan::cli
