// SIGINT / SIGTERM during a run: the handler only records the signal; the step loop
// finishes the current step (or wavefront block, engine/simulation.hpp), writes a
// checkpoint and the outputs, then exits with 128 + signal (130 for SIGINT, 143 for
// SIGTERM).
#pragma once

namespace granpipe {

/// Installs the handlers (idempotent).
void install_stop_handlers();
/// The signal received since installation, or 0.
int pending_stop_signal();
/// Forgets a received signal (tests).
void clear_stop_signal();

}  // namespace granpipe
