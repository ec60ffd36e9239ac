#include "run/analysis_json.hpp"

#include "analysis/json_record.hpp"
#include "run/result_file.hpp"
#include "run/run_files.hpp"

namespace granpipe {

GRANPIPE_JSON_FIELDS(AnalysedRun, directory, scenario, seed, steps, dt_s, grains, grain_radius_m,
                     radius_distribution, pipe_length_m, pipe_width_m, free_width_m,
                     total_grain_mass_kg)
GRANPIPE_JSON_FIELDS(AnalysisSettings, plug_threshold, dense_packing_phi, plug_threshold_given,
                     dense_fraction, min_plug_diameters, scan_dense_fractions, scan_bootstrap,
                     n_bootstrap, bootstrap_seed, min_tail, decorrelation_level)
GRANPIPE_JSON_FIELDS(AnalysisReport, granpipe_version, run, options, flow, transition, regime,
                     plugs, distances, spatial_spectrum, time_spectrum, velocity_profile)

AnalysisReport read_analysis_report(const std::filesystem::path& file) {
    const auto path = std::filesystem::is_directory(file) ? file / run_files::kAnalysis : file;
    return read_result_file<AnalysisReport>(path);
}

}  // namespace granpipe
