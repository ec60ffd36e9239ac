// The figures of `granpipe analyze`, drawn from analysis.json into DIR/figures/:
// distances between plugs on log-log axes with the fitted models, the spectrum in time
// with the fitted slope and the 4/3 law, the spatial spectrum with its largest peak,
// and the velocity profile with the parabola. Sections without data draw nothing.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace granpipe {

std::vector<std::filesystem::path> make_analysis_figures(const std::filesystem::path& run_dir,
                                                         const nlohmann::json& analysis,
                                                         const std::string& format = "png");

/// Distances (density points of a log histogram) with the CSN fits of `fit` drawn over
/// their range; used for one run and for pooled ensembles. `title` heads the chart.
void draw_distance_figure(const nlohmann::json& distances, const std::string& title,
                          const std::filesystem::path& path);

/// A Welch PSD (json with frequency_hz, power) with its fitted slope (json SpectralSlope).
void draw_time_spectrum_figure(const nlohmann::json& psd, const nlohmann::json& slope,
                               const std::string& title, const std::filesystem::path& path);

}  // namespace granpipe
