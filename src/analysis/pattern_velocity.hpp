// Velocity of the density pattern phi(x, t): how fast the dense bands travel, measured from
// the space-time cross-correlation of the density profiles, independently of any plug
// criterion or tracking. Dense regions travel with a velocity of their own, different from
// the centre of mass (Lee & Leibig, J. Phys. I France 4, 507 (1994)).
//
// At the default sampling (bins of 2R = 2 cm every 1,000 steps = 0.01 s) a band moves less
// than one bin between two samples, so the shift of the best integer overlap of successive
// profiles can only be 0 or 2 m/s. Two things resolve it: the peak of the correlation is
// located to a fraction of a bin (a parabola through its three highest points), and the
// profiles are compared over a longer lag, over which a band moves many bins.
//
// The lag matters for what is measured, not only for the resolution: at bins of 2R the
// profile also shows single grains, a texture that moves with the grains (near the
// centre-of-mass velocity) and is forgotten within a few hundredths of a second, while the
// dense bands keep their shape for tenths of a second and travel faster. Successive
// profiles are dominated by the texture; profiles 0.2 s apart by the bands. The ridge
// (apparent velocity against lag) shows the change from one to the other.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <vector>

#include "analysis/sample_summary.hpp"
#include "observe/density_series.hpp"

namespace granpipe::analysis {

struct PatternVelocityParams {
    /// Lag of the per-pair estimates (s), rounded to whole samples (at least one, at most
    /// half the record). 0.2 s: the grain texture is forgotten, a band has moved about
    /// 20 bins and is still recognisable.
    double lag_s = 0.2;
    /// At the first lag, shifts are searched within +-(this fraction of the bins): +-L/4;
    /// further lags follow the ridge (pattern_velocity).
    double max_shift_fraction = 0.25;
    /// Lags at which the ridge (mean correlation) is evaluated, evenly spread over
    /// 1..lag_samples.
    std::size_t ridge_points = 20;
    /// Locate the peak between bins (parabola through the best bin and its neighbours).
    /// false: the integer shift only (resolution one bin per lag).
    bool sub_bin = true;
};

struct PatternVelocity {
    /// Per-pair estimates: for every pair of profiles `lag_samples` apart (neither flat),
    /// the shift of the peak of their normalised cross-correlation over the time between
    /// them, in m/s.
    std::vector<double> pair_velocity_m_s;
    std::size_t lag_samples = 0;
    double lag_s = 0.0;  ///< mean time between the profiles of a pair (s)
    /// The ridge of the space-time correlation: at lags up to lag_samples, the mean time
    /// between the profiles (s), the shift of the peak of their mean cross-correlation (m),
    /// the apparent velocity shift / time (m/s) and the peak's height (1 for a pattern
    /// that only moved).
    std::vector<double> ridge_lag_s, ridge_displacement_m, ridge_velocity_m_s,
        ridge_peak_correlation;
    double bin_width_m = 0.0;
};

/// Measures the pattern velocity of a density field with at least 2 samples and 3 bins
/// (throws granpipe::InputError otherwise). Positive velocities point along +x.
PatternVelocity pattern_velocity(const DensitySeries& field,
                                 const PatternVelocityParams& params = {});

/// The ridge of a PatternVelocity, as a file keeps it.
struct PatternRidge {
    std::vector<double> lag_s, displacement_m, velocity_m_s, peak_correlation;
};

/// What a file keeps of a PatternVelocity: summarise_estimates of the per-pair
/// velocities (m/s), the lag and the ridge (and, written only, the method in words).
struct PatternVelocitySummary : SampleSummary {
    std::size_t lag_samples = 0;
    double lag_s = 0.0;
    PatternRidge ridge;
    double bin_width_m = 0.0;
};

PatternVelocitySummary summarise(const PatternVelocity& v);

void to_json(nlohmann::json& j, const PatternRidge& r);
void from_json(const nlohmann::json& j, PatternRidge& r);
void to_json(nlohmann::json& j, const PatternVelocitySummary& s);
void from_json(const nlohmann::json& j, PatternVelocitySummary& s);
/// The summary's JSON.
void to_json(nlohmann::json& j, const PatternVelocity& v);

}  // namespace granpipe::analysis
