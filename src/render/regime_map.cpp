#include "render/regime_map.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

#include "render/canvas.hpp"
#include "render/internal_plot_stream.hpp"

namespace granpipe::render {

namespace {

struct Rgb {
    double r, g, b;
};

/// One colour per regime, in the order the caller names them.
constexpr std::array<Rgb, 6> kRegimeColours{
    {{31, 90, 180}, {200, 40, 40}, {20, 130, 60}, {90, 90, 90}, {230, 140, 20}, {140, 60, 170}}};

/// The cell's colour: the regime's, mixed with white the more the nearer the threshold
/// (margin 0: 70 % white; margin 1: the full colour).
Rgb shaded(const Rgb& c, double margin) {
    const double m = std::isfinite(margin) ? std::clamp(margin, 0.0, 1.0) : 1.0;
    const double f = 0.3 + 0.7 * m;
    return {255 - f * (255 - c.r), 255 - f * (255 - c.g), 255 - f * (255 - c.b)};
}

constexpr PLINT kCellColour = 15;  // a cmap0 slot above the project's palette

void fill_box(plstream& pls, double x0, double y0, double x1, double y1, const Rgb& c) {
    pls.scol0(kCellColour, static_cast<PLINT>(std::lround(c.r)),
              static_cast<PLINT>(std::lround(c.g)), static_cast<PLINT>(std::lround(c.b)));
    pls.col0(kCellColour);
    PLFLT x[4] = {x0, x1, x1, x0};
    PLFLT y[4] = {y0, y0, y1, y1};
    pls.fill(4, x, y);
}

}  // namespace

void render_regime_map(const RegimeMap& m, const std::filesystem::path& path) {
    if (m.columns.empty() || m.rows.empty() || m.cells.empty())
        throw std::invalid_argument("render_regime_map: no cells");
    if (m.regimes.size() > kRegimeColours.size())
        throw std::invalid_argument(fmt::format("render_regime_map: {} regimes, at most {}",
                                                m.regimes.size(), kRegimeColours.size()));
    for (const RegimeMapCell& c : m.cells)
        if (c.column >= m.columns.size() || c.row >= m.rows.size() || c.regime >= m.regimes.size())
            throw std::invalid_argument("render_regime_map: a cell outside the map");
    const double nc = static_cast<double>(m.columns.size());
    const double nr = static_cast<double>(m.rows.size());
    Canvas canvas(path, m.width_pt, m.height_pt, m.png_pixels_per_point);
    {
        internal::PlotStream ps(canvas, {0.0, 0.0, m.width_pt, m.height_pt}, 0.8);
        plstream& pls = *ps;
        const double legend_w = 170.0;
        const auto vp = ps.viewport_of(
            {90.0, 40.0, m.width_pt - 90.0 - legend_w - 24.0, m.height_pt - 40.0 - 60.0});
        pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
        pls.wind(0.0, nc, 0.0, nr);
        for (const RegimeMapCell& c : m.cells) {
            const double x = static_cast<double>(c.column), y = static_cast<double>(c.row);
            fill_box(pls, x, y, x + 1.0, y + 1.0, shaded(kRegimeColours[c.regime], c.margin));
            if (std::isfinite(c.margin)) {
                pls.col0(internal::kBlack);
                pls.ptex(x + 0.5, y + 0.5, 1.0, 0.0, 0.5, fmt::format("{:.2f}", c.margin).c_str());
            }
        }
        pls.col0(internal::kBlack);
        pls.box("bc", 0.0, 0, "bc", 0.0, 0);
        for (std::size_t i = 0; i < m.columns.size(); ++i)
            pls.mtex("b", 1.5, (static_cast<double>(i) + 0.5) / nc, 0.5, m.columns[i].c_str());
        for (std::size_t j = 0; j < m.rows.size(); ++j)
            pls.mtex("l", 1.0, (static_cast<double>(j) + 0.5) / nr, 1.0, m.rows[j].c_str());
        pls.mtex("b", 3.5, 0.5, 0.5, m.x_label.c_str());
        pls.mtex("l", 7.0, 0.5, 0.5, m.y_label.c_str());
        pls.schr(0.0, 1.0);
        pls.mtex("t", 1.5, 0.5, 0.5, m.title.c_str());
        pls.schr(0.0, 0.8);

        // The legend: a square of each regime's full colour, and its name.
        const auto lp = ps.viewport_of({m.width_pt - legend_w - 10.0, 40.0, legend_w,
                                        24.0 * static_cast<double>(m.regimes.size() + 1)});
        pls.vpor(lp.xmin, lp.xmax, lp.ymin, lp.ymax);
        const double n = static_cast<double>(m.regimes.size() + 1);
        pls.wind(0.0, 1.0, 0.0, n);
        for (std::size_t k = 0; k < m.regimes.size(); ++k) {
            const double y = n - 1.0 - static_cast<double>(k);
            fill_box(pls, 0.0, y + 0.15, 0.15, y + 0.85, kRegimeColours[k]);
            pls.col0(internal::kBlack);
            pls.ptex(0.2, y + 0.5, 1.0, 0.0, 0.0, m.regimes[k].c_str());
        }
        pls.ptex(0.0, 0.5, 1.0, 0.0, 0.0, "paler: smaller margin");
    }
    canvas.finish();
}

}  // namespace granpipe::render
