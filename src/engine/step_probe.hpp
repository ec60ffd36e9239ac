// Where the wall-clock time of Simulation::advance goes: the time split `granpipe bench`
// prints (bench/bench_suite.cpp). A probe is attached to a simulation on purpose
// (Simulation::attach_probe); without one, the step loop reads no clock.
#pragma once

#include <chrono>

namespace granpipe {

struct StepProbe {
    double block_s =
        0.0;  ///< in wavefront blocks (their fallback reruns included), rebuilds excluded
    double single_s = 0.0;   ///< in steps run on their own, rebuilds excluded
    double rebuild_s = 0.0;  ///< in list rebuilds (NeighborList::time_rebuilds)
};

/// Runs part(); with a probe, adds its wall-clock time less that of the rebuilds it made to
/// the probe's `into` (&StepProbe::block_s or &StepProbe::single_s).
template <typename Part>
void time_part(StepProbe* probe, double StepProbe::*into, Part&& part) {
    if (probe == nullptr) {
        part();
        return;
    }
    using Clock = std::chrono::steady_clock;
    const double rebuilt = probe->rebuild_s;
    const auto t0 = Clock::now();
    part();
    const double span = std::chrono::duration<double>(Clock::now() - t0).count();
    probe->*into += span - (probe->rebuild_s - rebuilt);
}

}  // namespace granpipe
