// The standard speed benchmark behind `granpipe bench` (docs/performance.md): the paper's
// system in the plug-flow regime, and longer pipes at the paper's density, timed for each
// thread count. Prints a table and returns its rows.
#pragma once

#include <cstdint>
#include <iosfwd>
#include <vector>

#include "engine/simulation.hpp"

namespace granpipe {

struct BenchOptions {
    /// Grain counts of the pipe rows; each is the paper's plug-flow state (600 grains,
    /// after warmup_steps) tiled sizes[k] / 600 times along the axis: the paper's density
    /// and regime, pipe length L * sizes[k] / 600. Rounded to a multiple of 600.
    std::vector<std::int64_t> sizes{6000, 60000, 600000, 6000000};
    /// Timed steps per row; 0 picks max(200, 1.2e8 / grains) (quick: max(100, 2e7 / grains)).
    std::int64_t steps = 0;
    std::vector<int> threads{1, 2};     ///< OpenMP thread counts, one row each
    bool quick = false;                 ///< sizes up to 6e4 only, fewer steps
    bool paper_row = true;              ///< also time the paper's 600-grain system itself
    std::int64_t warmup_steps = 40000;  ///< steps of the paper's run before timing (plug flow)
    std::size_t block_steps = 0;  ///< SimulationParams::block_steps of the tiled rows (0: default)
};

struct BenchRow {
    const char* system;  ///< "paper" or "tiled"
    std::int64_t grains = 0;
    std::int64_t walls = 0;  ///< wall grains
    int threads = 1;
    std::int64_t steps = 0;      ///< timed steps (per repetition)
    double steps_per_s = 0;      ///< median over repetitions (wall-clock time)
    double cpu_steps_per_s = 0;  ///< the same per second of process CPU time (all threads)
    double grain_steps_per_s = 0;
    double ns_per_grain_step = 0;
    double peak_rss_bytes = 0;      ///< process peak RSS after the row (getrusage)
    double bytes_per_particle = 0;  ///< peak RSS / (grains + wall grains)
    /// One thread: ns per grain-step over that of the last one-thread row of 6,000 grains
    /// up to this one (the linear-cost target of docs/performance.md); NaN for several
    /// threads or without one.
    double cost_vs_6000 = 0;
    /// steps/s over those of the last earlier one-thread row of the same system (the
    /// thread speedup); NaN for one thread or without one.
    double speedup = 0;
    double blocked_share = 0;      ///< share of the timed steps run in wavefront blocks
    std::int64_t rolled_back = 0;  ///< blocks rerun step by step during the timing
};

/// Fills row.cost_vs_6000 and row.speedup from the rows measured before it.
void fill_ratios(const std::vector<BenchRow>& earlier, BenchRow& row);

/// The paper's system (Config{}) after `warmup_steps` steps: the plug-flow regime.
Simulation make_plug_flow_paper_system(std::int64_t warmup_steps);

/// `tiles` copies of the grains and wall grains of `base` (a system with `params`) side
/// by side along the axis, in a pipe `tiles` times as long (same width, density and flow
/// state). The motion history restarts from the forces of the tiled state.
/// block_steps > 0 replaces SimulationParams::block_steps.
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
