// analysis.json as a struct: what `granpipe analyze` measures on a run directory
// (run/analysis_report.hpp makes it), section by section as docs/analysis.md (section 8)
// lists them. A section that lacks data is not available and says why.
#pragma once

#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run/analysis_json_distances.hpp"
#include "run/analysis_json_flow.hpp"
#include "run/analysis_json_plugs.hpp"
#include "run/analysis_json_profile.hpp"
#include "run/analysis_json_spectra.hpp"
#include "run/result_section.hpp"

namespace granpipe {

/// "run": what was analysed, from config.toml and summary.json.
struct AnalysedRun {
    std::string directory;
    std::string scenario;
    std::uint64_t seed = 0;
    std::int64_t steps = 0;  ///< the last step of energies.csv
    double dt_s = 0.0;
    int grains = 0;
    double grain_radius_m = 0.0;
    std::string radius_distribution;  ///< "monodisperse" or "gaussian"
    double pipe_length_m = 0.0;
    double pipe_width_m = 0.0;
    double free_width_m = 0.0;  ///< between the wall grains' inner surfaces
    double total_grain_mass_kg = 0.0;
};

/// "options": the parameters of the analysis (run/analysis_report.hpp, AnalysisOptions),
/// with the plug threshold they gave.
struct AnalysisSettings {
    double plug_threshold = 0.0;
    double dense_packing_phi = 0.0;
    bool plug_threshold_given = false;
    double dense_fraction = 0.0;
    double min_plug_diameters = 0.0;
    std::vector<double> scan_dense_fractions;
    std::size_t scan_bootstrap = 0;
    std::size_t n_bootstrap = 0;
    std::uint64_t bootstrap_seed = 0;
    std::size_t min_tail = 0;
    double decorrelation_level = 0.0;
};

struct AnalysisReport {
    std::string granpipe_version;
    AnalysedRun run;
    AnalysisSettings options;
    Section<FlowSection> flow;
    Section<TransitionSection> transition;
    Regime regime;
    Section<PlugsSection> plugs;
    Section<DistancesSection> distances;
    Section<SpatialSection> spatial_spectrum;
    Section<TimeSpectrumSection> time_spectrum;
    Section<ProfileSection> velocity_profile;
};

void to_json(nlohmann::json& j, const AnalysedRun& r);
void from_json(const nlohmann::json& j, AnalysedRun& r);
void to_json(nlohmann::json& j, const AnalysisSettings& s);
void from_json(const nlohmann::json& j, AnalysisSettings& s);
void to_json(nlohmann::json& j, const AnalysisReport& r);
void from_json(const nlohmann::json& j, AnalysisReport& r);

/// DIR/analysis.json (or the file `file`); InputError naming the file and the key when it
/// is missing, not JSON, or lacks a key.
AnalysisReport read_analysis_report(const std::filesystem::path& file);

}  // namespace granpipe
