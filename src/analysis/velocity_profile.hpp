// Flatness of the axial velocity profile across the pipe (Poschel 1994: flat in the plug
// regime; a Poiseuille-like flow would be parabolic). Samples (y, v_x) are binned in y,
// then a parabola v = a + b s + c s^2, s = (y - y_centre)/(D/2) in [-1, 1], and a
// constant are fitted to the bin means by weighted least squares (GSL gsl_multifit_wlinear).
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

namespace granpipe::analysis {

struct VelocityProfileParams {
    double y_min_m = 0.0;  ///< lower wall, m
    double y_max_m = 0.0;  ///< upper wall, m (must be > y_min_m)
    std::size_t n_bins = 10;
    std::size_t wall_bins = 1;  ///< bins next to each wall excluded from the flatness measure
    /// The profile is called flat if |c| / |a| (relative centre-to-wall drop of the
    /// parabola) is below this, or c is not significant at 2 sigma. Default 0.1.
    double flat_tolerance = 0.1;
};

struct VelocityProfile {
    std::vector<double> y_centre_m;
    std::vector<double> v_mean_m_s;
    std::vector<double> v_error_m_s;  ///< std / sqrt(count) per bin (grains assumed independent)
    std::vector<std::size_t> count;
    double a = 0.0, b = 0.0,
           c = 0.0;  ///< parabola coefficients, m/s (c = centre-to-wall drop, sign -)
    double a_error = 0.0, b_error = 0.0, c_error = 0.0;
    double chi2_parabola = 0.0;       ///< per degree of freedom
    double chi2_constant = 0.0;       ///< per degree of freedom
    double constant_m_s = 0.0;        ///< weighted mean of the bin means
    double flatness = 0.0;            ///< (v_max - v_min) / |v_mean| over the central bins
    double relative_curvature = 0.0;  ///< |c| / |a|
    bool flat = false;
};

/// Throws granpipe::InputError if y and vx differ in length, or fewer than 3 bins are
/// populated.
VelocityProfile velocity_profile(std::span<const double> y_m, std::span<const double> vx_m_s,
                                 const VelocityProfileParams& params);

void to_json(nlohmann::json& j, const VelocityProfile& p);
void from_json(const nlohmann::json& j, VelocityProfile& p);

}  // namespace granpipe::analysis
