// Local slope of the time spectrum against frequency; see spectrum_slope_plot.hpp.
#include "render/spectrum_slope_plot.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "render/analysis_plots.hpp"

namespace granpipe::render {

void render_spectrum_slope(const SpectrumSlopeFigure& fig, const std::filesystem::path& path) {
    if (fig.frequency_hz.empty() || fig.frequency_hz.size() != fig.alpha.size())
        throw std::invalid_argument("render_spectrum_slope: no local slopes");
    Chart c;
    c.title = fig.title;
    c.x_label = "frequency f (Hz)";
    c.y_label = "local α = -d log P / d log f";
    c.log_x = true;
    c.series.push_back({"local slope (half-decade windows)",
                        fig.frequency_hz,
                        fig.alpha,
                        {},
                        SeriesStyle::Points,
                        SeriesColour::Blue});
    const double lo = fig.frequency_hz.front(), hi = fig.frequency_hz.back();
    c.series.push_back(
        {"4/3", {lo, hi}, {4.0 / 3.0, 4.0 / 3.0}, {}, SeriesStyle::Dashed, SeriesColour::Black});
    if (fig.fit_f_lo_hz > 0.0 && fig.fit_f_hi_hz > fig.fit_f_lo_hz) {
        const std::vector<double> x{fig.fit_f_lo_hz, fig.fit_f_hi_hz};
        c.series.push_back(
            {fmt::format("fit α = {:.2f} ± {:.2f}", fig.fit_alpha, fig.fit_alpha_error),
             x,
             {fig.fit_alpha, fig.fit_alpha},
             {},
             SeriesStyle::Line,
             SeriesColour::Red});
        for (double sign : {-1.0, 1.0}) {
            const double a = fig.fit_alpha + sign * fig.fit_alpha_error;
            c.series.push_back({"", x, {a, a}, {}, SeriesStyle::Dotted, SeriesColour::Red});
        }
    }
    if (fig.grain_passage_hz > 0.0) c.markers.push_back({fig.grain_passage_hz, "v / 2R"});
    if (fig.f_top_hz > 0.0) c.markers.push_back({fig.f_top_hz, "f#dtop#u"});
    if (!fig.note.empty()) c.notes.push_back(fig.note);
    render_chart(c, path);
}

}  // namespace granpipe::render
