// The standard speed benchmark behind `granpipe bench` (docs/performance.md): the paper's
// system in the plug-flow regime, and longer pipes at the paper's density, timed for each
// thread count, in interleaved rounds. Prints a table and returns its rows.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <limits>
#include <vector>

#include "engine/simulation.hpp"

namespace granpipe {

struct BenchOptions {
    /// Grain counts of the pipe rows; each is the paper's plug-flow state (600 grains,
    /// after warmup_steps) tiled sizes[k] / 600 times along the axis: the paper's density
    /// and regime, pipe length L * sizes[k] / 600. Rounded to a multiple of 600.
    std::vector<std::int64_t> sizes{6000, 60000, 600000, 6000000};
    /// Timed steps per window; 0 picks max(200, 1.2e8 / grains) (quick: max(100, 2e7 / grains)).
    std::int64_t steps = 0;
    /// OpenMP thread counts, one row each (a count given twice is timed once).
    std::vector<int> threads{1, 2};
    /// Rounds per system. Each round times one window per thread count, the order reversed
    /// every other round, and next to the one-thread window a window of the 6,000-grain
    /// reference: every ratio is taken between windows run side by side, so that a host
    /// whose speed drifts over minutes shifts both sides of it alike.
    int rounds = 3;
    bool quick = false;                 ///< sizes up to 6e4 only, fewer steps
    bool paper_row = true;              ///< also time the paper's 600-grain system itself
    std::int64_t warmup_steps = 40000;  ///< steps of the paper's run before timing (plug flow)
    std::size_t block_steps = 0;  ///< WavefrontParams::block_steps of the tiled rows (0: default)
    /// Also time every system with a contact law that keeps history (history_law()), each
    /// window next to the paper's law's window of the same system and thread count; its
    /// rows are named "<system>-h".
    bool history_law = true;
};

/// The law of the "-h" rows: the paper's with the Cundall-Strack tangential spring
/// (Mindlin's stiffness, kappa = 0.8) in place of the viscous friction.
ContactLaw history_law(const ContactLaw& paper);

/// A ratio measured once per round: its median over the rounds and its range.
struct PairedRatio {
    double median = std::numeric_limits<double>::quiet_NaN();  ///< NaN: not measured
    double low = std::numeric_limits<double>::quiet_NaN();
    double high = std::numeric_limits<double>::quiet_NaN();
};

struct BenchRow {
    const char* system;  ///< "paper" or "tiled"; "paper-h", "tiled-h": with history_law()
    std::int64_t grains = 0;
    std::int64_t walls = 0;  ///< wall grains
    int threads = 1;
    std::int64_t steps = 0;      ///< timed steps per window
    int rounds = 0;              ///< windows timed (one per round)
    double steps_per_s = 0;      ///< median over the rounds (wall-clock time)
    double cpu_steps_per_s = 0;  ///< the same per second of process CPU time (all threads)
    double grain_steps_per_s = 0;
    double ns_per_grain_step = 0;
    double peak_rss_bytes = 0;      ///< process peak RSS after the row (getrusage)
    double bytes_per_particle = 0;  ///< peak RSS / grains and wall grains of every live system
    /// One thread: ns per grain-step over that of the 6,000-grain pipe on one thread in
    /// the window next to it, round by round (the linear-cost target of
    /// docs/performance.md); not measured for several threads.
    PairedRatio cost_vs_6000;
    /// steps/s over those of the one-thread window of the same round and system (the
    /// thread speedup); not measured for one thread or without a one-thread row.
    PairedRatio speedup;
    /// The host's own speedup for this thread count in the same rounds (as `speedup`):
    /// register-only arithmetic, and streaming reads of this system's store
    /// (bench/host_yardstick.hpp). speedup / host_arithmetic is granpipe's share of it.
    PairedRatio host_arithmetic, host_streaming;
    /// A "-h" row: ns per grain-step over that of the paper's law on the same system and
    /// thread count, in the window next to it, round by round (the 1.3x budget of a law
    /// with history, docs/performance.md); not measured for the paper's law's rows.
    PairedRatio cost_vs_paper_law;
    double blocked_share = 0;  ///< share of the timed steps run in wavefront blocks
    /// Shares of the timed wall-clock time (all rounds) spent in list rebuilds and in steps
    /// run on their own, outside blocks, rebuilds excluded (StepProbe); the rest is blocks.
    double rebuild_time_share = 0;
    double plain_time_share = 0;
    std::int64_t rolled_back = 0;  ///< blocks rerun step by step during the timing
};

/// numerator[r] / denominator[r] over the rounds both have: median, lowest, highest.
PairedRatio paired_ratio(const std::vector<double>& numerator,
                         const std::vector<double>& denominator);

/// The thread counts in the order given, each once.
std::vector<int> distinct_thread_counts(const std::vector<int>& threads);

/// The paper's system (Config{}) after `warmup_steps` steps: the plug-flow regime.
Simulation make_plug_flow_paper_system(std::int64_t warmup_steps);

/// `tiles` copies of the grains and wall grains of `base` (a system with `params`) side
/// by side along the axis, in a pipe `tiles` times as long (same width, density and flow
/// state). The motion history restarts from the forces of the tiled state.
/// block_steps > 0 replaces WavefrontParams::block_steps.
Simulation tile_along_axis(const Particles& base, const SimulationParams& params,
                           std::int64_t tiles, std::size_t block_steps = 0);
/// The same for the state of a simulation.
inline Simulation tile_along_axis(const Simulation& base, std::int64_t tiles) {
    return tile_along_axis(base.particles(), base.params(), tiles);
}

/// Process peak resident set size (bytes).
double peak_rss_bytes();

/// Runs the suite, prints a table (one row per system and thread count) to `out`.
std::vector<BenchRow> run_bench_suite(const BenchOptions& options, std::ostream& out);

}  // namespace granpipe
