// A signal a run raises on itself at a chosen point, for tests of interruptions that do
// not depend on timing (a test that sleeps and hopes the run is half-way is a flaky test).
// Test-only: set through the environment, undocumented for users.
//   GRANPIPE_TEST_SIGNAL=<SIG>@<WHEN>
//     SIG   INT, TERM, KILL or STOP (STOP pauses the run until the test sends SIGCONT,
//           so that it can change the run directory at a known point)
//     WHEN  N             once the run has reached step N and written everything due at
//                         it (rows, snapshot, checkpoint); N is made a step at which the
//                         run looks at its outputs
//           start         before anything is written (the handlers are in, the run
//                         directory does not exist yet)
//           checkpoint-N  half-way through writing the checkpoint of step N: the first
//                         half of checkpoint.bin.part is on disk
//           post-run      as the analysis and figures after the run begin
// The signal is raised once per process.
#pragma once

#include <cstdint>
#include <optional>

namespace granpipe::test_signal {

enum class Point { Start, Step, CheckpointWrite, PostRun };

/// Raises the signal if GRANPIPE_TEST_SIGNAL names this point (and step). Throws
/// InputError for a malformed value.
void at(Point point, std::int64_t step = 0);

/// The step N of a "SIG@N" hook that has not fired yet, so that the run stops there.
std::optional<std::int64_t> pending_step();

}  // namespace granpipe::test_signal
