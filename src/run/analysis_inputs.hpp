// Reading the samplers' files that `granpipe plot` does not need (profile.csv,
// windows.csv; samplers.cpp writes them), the grains at rest in the snapshots and the
// final state, and the density field as the analysis library wants it.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "observe/density_series.hpp"
#include "run/run_data.hpp"

namespace granpipe {

/// profile.csv: per density sample, the mean axial velocity vx (m/s) and grain count n in
/// Samplers::kProfileBins bins across the free width of the pipe.
struct ProfileSeries {
    std::vector<std::int64_t> step;
    std::vector<double> time_s;
    std::vector<std::vector<double>> vx_m_s;  ///< [sample][bin]
    std::vector<std::vector<double>> count;   ///< [sample][bin]
    double y_lo_m = 0.0, y_hi_m = 0.0;        ///< the walls' inner surfaces
};

/// windows.csv: grains whose centre lies in fixed windows [x_w, x_w + 4R), every
/// Samplers::kWindowEvery steps.
struct WindowSeries {
    std::vector<std::int64_t> step;
    std::vector<double> time_s;
    std::vector<std::vector<double>> count;  ///< [window][sample]
    double window_length_m = 0.0;
};

ProfileSeries read_profile(const RunData& run);
WindowSeries read_windows(const RunData& run);

/// The fraction of grains at rest (|v_x| < rest speed) in each snapshot before final_step
/// and in final.csv (taken at final_step), in step order; empty without either.
struct RestingStates {
    std::vector<std::int64_t> step;
    std::vector<double> fraction;
};
RestingStates read_resting_fractions(const RunData& run, std::int64_t final_step,
                                     double rest_speed_m_s);

/// The density series restricted to samples with first_step <= step <= last_step.
DensitySeries density_series_between(
    const DensitySeries& d, std::int64_t first_step,
    std::int64_t last_step = std::numeric_limits<std::int64_t>::max());

}  // namespace granpipe
