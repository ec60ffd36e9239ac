// The free-fall-to-plateau transition of the kinetic-energy history (Poschel 1994: E_k
// follows free fall, then near 35,000 steps the flow turns unstable and E_k stays roughly
// constant; see docs/model.md "What the paper reports", item 1).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>

#include "analysis/autocorrelation.hpp"

namespace granpipe::analysis {

struct TransitionParams {
    double total_mass_kg = 0.0;  ///< M of all grains (per unit depth if energies are)
    double gravity_m_s2 = 9.81;  ///< g
    /// Departure: first sample (with t > 0) where e_kin / E_ff < 1 - tolerance, E_ff the
    /// free-fall energy 1/2 M (g t)^2 (grains at rest at t = 0). Default 0.05.
    double tolerance = 0.05;
    /// ... and stays below for this many consecutive samples (rejects single-sample noise).
    std::size_t min_consecutive = 3;
    /// Plateau = samples with t >= t_peak + settle_fraction (t_end - t_peak): the later half
    /// of the post-peak record by default.
    double settle_fraction = 0.5;
};

struct Transition {
    bool departed = false;
    std::int64_t departure_step = 0;
    double departure_time_s = 0.0;
    std::int64_t peak_step = 0;
    double peak_time_s = 0.0;
    double peak_e_kin = 0.0;
    double peak_ratio_to_free_fall = 0.0;  ///< e_kin / E_ff at the peak
    bool has_plateau = false;
    std::int64_t plateau_start_step = 0;
    std::int64_t plateau_end_step = 0;  ///< last sample of the plateau (the record's end)
    SeriesStatistics plateau_e_kin;
    SeriesStatistics plateau_e_rot;         ///< empty (n = 0) if e_rot not given
    SeriesStatistics plateau_rot_over_kin;  ///< e_rot / e_kin on the plateau
};

/// step, time_s, e_kin (J) of equal length; e_rot (J) optional (empty or same length).
/// Throws granpipe::InputError on ragged input, fewer than 4 samples or M <= 0.
Transition detect_transition(std::span<const std::int64_t> step, std::span<const double> time_s,
                             std::span<const double> e_kin, std::span<const double> e_rot,
                             const TransitionParams& params);

/// The first contact of a run that starts without any: before it the grains fall freely
/// and their transverse velocities stay exactly as drawn, so the transverse kinetic energy
/// (J) keeps its first value; returns the first step at which it differs from that by
/// more than `relative_tolerance`, or -1 if it never does. Resolution: the sampling.
std::int64_t first_contact_step(std::span<const std::int64_t> step,
                                std::span<const double> e_transverse,
                                double relative_tolerance = 1e-9);

void to_json(nlohmann::json& j, const Transition& t);
void from_json(const nlohmann::json& j, Transition& t);

}  // namespace granpipe::analysis
