// The figures of the analysis, drawn from analysis.json: distances between plugs on
// log-log axes with the fitted models, the spectrum in time with the fitted slope and the
// 4/3 law, the spatial spectrum with its largest peak, and the velocity profile with the
// fitted parabola over the free width it was fitted on. Sections without data draw nothing.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "render/analysis_plots.hpp"

namespace granpipe {

/// Draws every analysis figure `analysis` has data for into `figures_dir` (which must
/// exist; make_figures passes the new set's directory); returns the files written. A
/// figure the data cannot make is skipped; a file that cannot be written throws.
std::vector<std::filesystem::path> make_analysis_figures(const std::filesystem::path& figures_dir,
                                                         const nlohmann::json& analysis,
                                                         const std::string& format = "png");

/// The velocity profile (section velocity_profile) against the distance from the lower
/// wall's inner surface in units of R, with the fitted parabola and constant drawn over
/// the free width they were fitted on; `run` is the run section (R, D, free width).
render::Chart velocity_profile_chart(const nlohmann::json& profile, const nlohmann::json& run);

/// The averaged spatial spectrum against 1/lambda in cycles per m, its peak marked.
render::Chart spatial_spectrum_chart(const nlohmann::json& spectrum);

/// "p = 0.42", or "p < 1/B = 0.001 (B = 1000)" when no bootstrap replicate was as far
/// from the model as the data (a goodness_of_fit section).
std::string bootstrap_p_text(const nlohmann::json& goodness_of_fit);

/// The chart of draw_distance_figure; throws std::invalid_argument without a histogram.
render::Chart distance_chart(const nlohmann::json& distances, const std::string& title);

/// Distances (density points of a log histogram) with the CSN fits of `fit` drawn over
/// their range; used for one run and for pooled ensembles. `title` heads the chart.
void draw_distance_figure(const nlohmann::json& distances, const std::string& title,
                          const std::filesystem::path& path);

/// A Welch PSD (json with frequency_hz, power) with its fitted slope (json SpectralSlope).
void draw_time_spectrum_figure(const nlohmann::json& psd, const nlohmann::json& slope,
                               const std::string& title, const std::filesystem::path& path);

}  // namespace granpipe
