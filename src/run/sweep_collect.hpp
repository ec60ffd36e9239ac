// The tables of a sweep (docs/sweeps.md), made from its member directories only, so that
// collecting again gives the same bytes: DIR/sweep.csv, one row per member (the varied
// keys, the seed, the regime and its margin, the measured numbers), and DIR/sweep.json,
// per grid point the regimes counted and each number's mean and standard error over the
// seeds. Both written atomically.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "analysis/regime.hpp"
#include "run/sweep.hpp"

namespace granpipe {

/// The tables' file names in the sweep's directory.
inline constexpr const char* kSweepCsvFile = "sweep.csv";
inline constexpr const char* kSweepJsonFile = "sweep.json";

/// The measured numbers of a member, in sweep.csv's column order (absent: not measured,
/// an empty field).
struct SweepMeasures {
    std::optional<double> departure_step;          ///< the transition from free fall
    std::optional<double> first_contact_step;      ///< the first collision
    std::optional<double> mean_area_fraction;      ///< phi over the regime's samples and bins
    std::optional<double> density_fluctuation;     ///< mean over samples of std(phi) / mean(phi)
    std::optional<double> mean_speed_m_s;          ///< centre-of-mass velocity along the axis
    std::optional<double> mass_flux_kg_s;          ///< M v_com / L through a cross-section
    std::optional<double> plugs_per_sample;        ///< mean
    std::optional<double> plug_length_m;           ///< mean
    std::optional<double> plug_velocity_m_s;       ///< tracked plugs
    std::optional<double> plug_turnover;           ///< nucleations + dissolutions
    std::optional<double> time_spectrum_alpha;     ///< P(f) ~ f^-alpha
    std::optional<double> plateau_e_kin_J;         ///< mean kinetic energy on the plateau
    std::optional<double> final_resting_fraction;  ///< grains at rest in the last state
    std::optional<double> free_fall_shortfall;     ///< 1 - e_kin / E_ff at the end
};

/// The measure names, in column order, and each one's value.
const std::vector<std::pair<const char*, std::optional<double> SweepMeasures::*>>&
sweep_measure_columns();

struct SweepRow {
    std::string member;  ///< directory name
    std::size_t point = 0;
    std::uint64_t seed = 0;
    std::vector<std::string> values;  ///< of the varied keys
    std::string status;               ///< "complete" or "blew_up"
    std::string regime;               ///< analysis::regime_name, or "blew_up"
    std::optional<double> margin;
    std::string deciding;  ///< the quantity nearest its threshold
    std::int64_t steps = 0;
    SweepMeasures measures;
};

/// One member's row from its directory (summary.json, analysis.json, energies.csv,
/// density.csv). Throws InputError naming the file when one is missing or malformed.
SweepRow collect_member(const SweepPlan& plan, std::size_t member,
                        const analysis::RegimeThresholds& thresholds = {});

/// sweep.csv's text.
std::string sweep_csv(const SweepPlan& plan, const std::vector<SweepRow>& rows);
/// sweep.json's document.
nlohmann::json sweep_json(const SweepPlan& plan, const std::vector<SweepRow>& rows);

/// Every member's row, then DIR/sweep.csv and DIR/sweep.json written atomically.
/// Throws InputError naming a member that is not complete.
std::vector<SweepRow> collect_sweep(const SweepPlan& plan);

}  // namespace granpipe
