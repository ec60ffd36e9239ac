// Range and consistency checks of a Config (errors), and physics warnings (a run may
// proceed). Error messages name the key and where its value came from, e.g.
// "scen.toml:3: 'integration.dt_s' must be > 0 (got -1e-05)".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "scenario/config.hpp"
#include "state/memory_budget.hpp"

namespace granpipe {

/// Typical impact speed used to judge whether dt resolves a contact (m/s). The
/// relative speed of colliding grains in the paper's run is of this order; t_c
/// depends on it only as v^(-1/5).
inline constexpr double kTypicalImpactSpeed_m_s = 1.0;

/// Fewest time steps per typical contact without a warning.
inline constexpr double kMinStepsPerContact = 10.0;

/// Largest gamma * dt without a warning.
inline constexpr double kMaxGammaDt = 0.1;

/// Most steps of a run (scenario.steps, --steps): 30 years at a million steps per second,
/// far enough from 2^63 that no step arithmetic overflows.
inline constexpr std::int64_t kMaxSteps = 1'000'000'000'000'000;
/// Most characters of scenario.name (it names the run directory).
inline constexpr std::size_t kMaxNameLength = 100;
/// Longest pipe, in grain radii: positions along it keep about 1e-7 R.
inline constexpr double kMaxLengthInRadii = 1e9;
/// Widest pipe, in grain radii: 10,000 lanes of grains across. The initial packing keeps
/// a cursor per lane and checks each new grain against the last few rows of every lane,
/// so its cost grows as grains x lanes; a narrow-pipe simulator needs far fewer lanes.
inline constexpr double kMaxWidthInRadii = 2e4;
/// Bounds of integration.dt_s (s): dt^5 stays a normal double in the Gear predictor.
inline constexpr double kMinTimeStep_s = 1e-15;
inline constexpr double kMaxTimeStep_s = 1.0;
/// Largest integration.skin_rel: a larger skin lists much of the pipe as neighbours.
inline constexpr double kMaxSkinRel = 5.0;
/// Most density bins along the pipe (each row of density.csv holds one number per bin).
inline constexpr double kMaxDensityBins = 1e6;

/// Whether validate() checks that files named by the Config exist. A checkpoint's
/// Config is validated without: its run no longer reads grains.initial_state.
enum class FileChecks { Check, Skip };

/// Throws InputError on the first invalid value: every key's range (docs/config.md),
/// enums, geometry that cannot hold a grain, more grains than the initial packing fits
/// or than the machine's memory holds (`memory`), a missing initial-state file.
void validate(const Config& config, FileChecks files = FileChecks::Check,
              const AvailableMemory& memory = available_memory());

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
