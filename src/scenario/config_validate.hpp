// Range and consistency checks of a Config (errors), and physics warnings (a run may
// proceed). Error messages name the key and where its value came from, e.g.
// "scen.toml:3: 'integration.dt_s' must be > 0 (got -1e-05)".
#pragma once

#include <string>
#include <vector>

#include "scenario/config.hpp"

namespace granpipe {

/// Fraction of the pipe's free area (L times the width between the wall grains'
/// inner edges) that the grains may cover at most.
inline constexpr double kMaxAreaFraction = 0.9;

/// Typical impact speed used to judge whether dt resolves a contact (m/s). The
/// relative speed of colliding grains in the paper's run is of this order; t_c
/// depends on it only as v^(-1/5).
inline constexpr double kTypicalImpactSpeed_m_s = 1.0;

/// Fewest time steps per typical contact without a warning.
inline constexpr double kMinStepsPerContact = 10.0;

/// Largest gamma * dt without a warning.
inline constexpr double kMaxGammaDt = 0.1;

/// Throws InputError on the first invalid value (ranges, enums, geometry that cannot
/// hold a grain, more grains than fit, a missing initial-state file).
void validate(const Config& config);

/// Radius of the smallest grain the distribution can produce (m): R, or R (1 - 3 sigma).
double smallest_grain_radius(const Config& config);

/// Radius of the largest grain the distribution can produce (m): R, or R (1 + 3 sigma).
double largest_grain_radius(const Config& config);

/// Duration of an elastic head-on Hertz contact between two of the smallest grains at
/// kTypicalImpactSpeed_m_s (s): t_c = 3.218065 (m_eff^2 / (k_N^2 v))^(1/5), m_eff = m/2
/// (docs/model.md, "Contact law").
double typical_contact_time_s(const Config& config);

/// Physics warnings (one line each): dt resolves a contact by fewer than
/// kMinStepsPerContact steps; gamma_N dt or gamma_S dt above kMaxGammaDt.
std::vector<std::string> collect_warnings(const Config& config);

}  // namespace granpipe
