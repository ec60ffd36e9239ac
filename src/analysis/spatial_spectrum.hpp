// Spatial power spectrum of periodic density profiles, averaged over samples, and a test
// of whether one wavenumber dominates (does the pattern have a definite wavelength?
// Poschel 1994 reports it has not). Periodogram statistics: M averaged independent
// profiles make each ordinate S(q) chi^2(2M)/(2M) (Priestley, "Spectral Analysis and Time
// Series", 1981, sec. 6.1); the ratio of the peak to the mean of 2h neighbouring ordinates
// is then F(2M, 4hM)-distributed under "no peak" (Fisher-type test; GSL F distribution).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

struct SpatialPeakParams {
    std::size_t neighbours = 3;  ///< h: ordinates each side forming the local background
    double significance = 0.01;  ///< a peak is dominant if its global p-value is below this
    /// Number of independent profiles M used in the statistics; 0 = number of profiles
    /// given. Successive snapshots are correlated: pass the number of decorrelated samples
    /// (total time / decorrelation time), or the test is over-confident.
    double effective_samples = 0.0;
};

struct SpatialSpectrum {
    std::vector<std::size_t> mode;         ///< m = 0..nb/2
    std::vector<double> wavenumber_per_m;  ///< q = m / L, in 1/m
    std::vector<double> wavelength_m;      ///< L / m (infinite for m = 0)
    std::vector<double> power;             ///< one-sided, sum_m P_m dq = mean variance of phi; in m
    double pipe_length_m = 0.0;
    std::size_t n_profiles = 0;

    // Peak test
    std::size_t peak_mode = 0;       ///< m* of the largest ordinate, 1 <= m* < nb/2
    double peak_wavelength_m = 0.0;  ///< L / m*
    double prominence = 0.0;         ///< P(m*) / mean of its 2h neighbours
    double p_local = 1.0;            ///< Q_F(prominence; 2M, 2 n_nb M)
    double p_global = 1.0;           ///< 1 - (1 - p_local)^K, K = number of candidate modes
    bool peak_at_edge = false;       ///< background one-sided (m* near 1 or nb/2)
    bool dominant = false;           ///< p_global < significance
};

/// Profiles must all have the same number of bins nb >= 16; bin_width_m = w in m. Each
/// profile has its mean removed and is transformed with FFTW (r2c, no window: the profile
/// is periodic). Throws granpipe::InputError on empty or ragged input.
SpatialSpectrum spatial_power_spectrum(std::span<const std::vector<double>> profiles,
                                       double bin_width_m, const SpatialPeakParams& params = {});

void to_json(nlohmann::json& j, const SpatialSpectrum& s);
void from_json(const nlohmann::json& j, SpatialSpectrum& s);

}  // namespace granpipe::analysis
