// Charts of the analysis (docs/analysis.md): one generic x-y chart drawn by PLplot, with
// linear or logarithmic axes, several series (lines, dashed lines, points, points with
// error bars), vertical markers and a legend below the plot, where it hides no data. The analysis
// figures (distances on log-log axes with the fits, spectra with the fitted slope, the velocity
// profile, the twin divergence) are all instances; the run layer fills them from analysis.json.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace granpipe::render {

enum class SeriesStyle { Line, Dashed, Dotted, Points, PointsWithErrors };

/// Colours of the project palette (render/internal_plot_stream.hpp).
enum class SeriesColour { Black, Blue, Red, Grey, Green };

struct ChartSeries {
    std::string label;  ///< legend text ("" = not in the legend)
    std::vector<double> x, y;
    std::vector<double> y_error;  ///< PointsWithErrors only: half-widths
    SeriesStyle style = SeriesStyle::Line;
    SeriesColour colour = SeriesColour::Blue;
};

struct ChartMarker {
    double x = 0.0;  ///< vertical line at x (data units)
    std::string label;
};

struct Chart {
    std::string title;
    std::string x_label, y_label;
    /// Non-positive values are left out on log axes; a log axis shows at least two
    /// labelled decades. A linear axis of very small or large numbers carries its power
    /// of ten in its label ("(10^-3 J)").
    bool log_x = false, log_y = false;
    std::vector<ChartSeries> series;
    std::vector<ChartMarker> markers;
    std::vector<std::string> notes;  ///< lines of text in the top left corner
    double width_pt = 640.0;
    double height_pt = 420.0;  ///< without the legend, which adds its rows below
    double png_pixels_per_point = 2.0;
};

/// Writes the chart to `path` (.png, .svg or .pdf). Throws std::invalid_argument if no
/// series has a drawable point or a series' x and y differ in length.
void render_chart(const Chart& chart, const std::filesystem::path& path);

}  // namespace granpipe::render
