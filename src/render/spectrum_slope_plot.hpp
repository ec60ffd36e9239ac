// The local slope of the time spectrum against frequency (docs/figures.md): where the
// spectrum of the grain count in a fixed window is a straight line on log-log axes, and
// where it is not. Draws the local alpha (-d log P / d log f over half a decade), the
// straight-range fit as a horizontal band over its range, the 4/3 law, and the grain
// passage frequency v / 2R with the top of the fit range.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace granpipe::render {

struct SpectrumSlopeFigure {
    std::vector<double> frequency_hz;  ///< centres of the local-slope windows
    std::vector<double> alpha;         ///< local alpha at each
    /// The fit (alpha +- error over [f_lo, f_hi]); drawn only if f_hi > f_lo > 0.
    double fit_alpha = 0.0, fit_alpha_error = 0.0, fit_f_lo_hz = 0.0, fit_f_hi_hz = 0.0;
    double grain_passage_hz = 0.0;  ///< marked if > 0
    double f_top_hz = 0.0;          ///< marked if > 0
    std::string title = "Local slope of the spectrum in time";
    std::string note;  ///< one line under the title ("" = none)
};

/// Writes the figure to `path` (.png, .svg or .pdf). Throws std::invalid_argument without
/// local slopes.
void render_spectrum_slope(const SpectrumSlopeFigure& figure, const std::filesystem::path& path);

}  // namespace granpipe::render
