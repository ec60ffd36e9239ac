// The figures of the analysis, drawn from its report (analysis.json): distances between
// plugs on log-log axes with the fitted models, the spectrum in time with the fitted slope
// and the 4/3 law, the spatial spectrum with its largest peak, and the velocity profile
// with the fitted parabola over the free width it was fitted on. Sections without data
// draw nothing.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "analysis/power_law_gof.hpp"
#include "analysis/spatial_spectrum.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/velocity_profile.hpp"
#include "render/analysis_plots.hpp"
#include "run/analysis_json.hpp"

namespace granpipe {

/// Draws every analysis figure `analysis` has data for into `figures_dir` (which must
/// exist; make_figures passes the new set's directory); returns the files written. A
/// figure the data cannot make is skipped; a file that cannot be written throws.
std::vector<std::filesystem::path> make_analysis_figures(const std::filesystem::path& figures_dir,
                                                         const AnalysisReport& analysis,
                                                         const std::string& format = "png");

/// The velocity profile against the distance from the lower wall's inner surface in units
/// of R, with the fitted parabola and constant drawn over the free width they were fitted
/// on; `run` gives R, D and the free width (std::invalid_argument without them).
render::Chart velocity_profile_chart(const analysis::VelocityProfile& profile,
                                     const AnalysedRun& run);

/// The averaged spatial spectrum against 1/lambda in cycles per m, its peak marked.
render::Chart spatial_spectrum_chart(const analysis::SpatialSpectrum& spectrum);

/// "p = 0.42", or "p < 1/B = 0.001 (B = 1000)" when no bootstrap replicate was as far
/// from the model as the data.
std::string bootstrap_p_text(const analysis::PowerLawGof& goodness_of_fit);

/// The chart of draw_distance_figure; throws std::invalid_argument without a histogram.
render::Chart distance_chart(const DistanceSet& distances, const std::string& title);

/// Distances (density points of a log histogram) with the CSN fits drawn over their
/// range; used for one run and for pooled ensembles. `title` heads the chart.
void draw_distance_figure(const DistanceSet& distances, const std::string& title,
                          const std::filesystem::path& path);

/// A Welch PSD (power against frequency) with its fitted slope (none: nullptr).
void draw_time_spectrum_figure(const std::vector<double>& frequency_hz,
                               const std::vector<double>& power,
                               const analysis::SpectralSlope* slope, const std::string& title,
                               const std::filesystem::path& path);

}  // namespace granpipe
