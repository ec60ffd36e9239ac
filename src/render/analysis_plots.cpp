#include "render/analysis_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/canvas.hpp"
#include "render/internal_plot_stream.hpp"

namespace granpipe::render {

namespace {

using internal::CanvasBox;
using internal::PlotStream;

PLINT colour_index(SeriesColour c) {
    switch (c) {
        case SeriesColour::Black:
            return internal::kBlack;
        case SeriesColour::Blue:
            return internal::kBlue;
        case SeriesColour::Red:
            return internal::kRed;
        case SeriesColour::Grey:
            return internal::kGrey;
        case SeriesColour::Green:
            return internal::kGreen;
    }
    return internal::kBlack;
}

PLINT line_style(SeriesStyle s) {
    if (s == SeriesStyle::Dashed) return 2;
    if (s == SeriesStyle::Dotted) return 3;
    return 1;
}

bool is_points(SeriesStyle s) {
    return s == SeriesStyle::Points || s == SeriesStyle::PointsWithErrors;
}

struct Mapped {
    std::vector<PLFLT> x, y, lo, hi;
};

// The drawable points of a series in axis coordinates (log10 on log axes).
Mapped map_series(const Chart& c, const ChartSeries& s) {
    Mapped m;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        const double x = s.x[i], y = s.y[i];
        if (!std::isfinite(x) || !std::isfinite(y)) continue;
        if ((c.log_x && x <= 0.0) || (c.log_y && y <= 0.0)) continue;
        m.x.push_back(c.log_x ? std::log10(x) : x);
        m.y.push_back(c.log_y ? std::log10(y) : y);
        const double e = i < s.y_error.size() && std::isfinite(s.y_error[i]) ? s.y_error[i] : 0.0;
        double lo = y - e, hi = y + e;
        if (c.log_y) lo = lo > 0.0 ? std::log10(lo) : m.y.back() - 1.0, hi = std::log10(hi);
        m.lo.push_back(lo);
        m.hi.push_back(hi);
    }
    return m;
}

}  // namespace

void render_chart(const Chart& c, const std::filesystem::path& path) {
    std::vector<Mapped> mapped;
    double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
    for (const auto& s : c.series) {
        if (s.x.size() != s.y.size())
            throw std::invalid_argument("chart '" + c.title + "': x and y differ in length");
        mapped.push_back(map_series(c, s));
        const Mapped& m = mapped.back();
        for (std::size_t i = 0; i < m.x.size(); ++i) {
            x0 = std::min(x0, m.x[i]);
            x1 = std::max(x1, m.x[i]);
            y0 = std::min(y0, is_points(s.style) ? m.lo[i] : m.y[i]);
            y1 = std::max(y1, is_points(s.style) ? m.hi[i] : m.y[i]);
        }
    }
    if (!std::isfinite(x0)) throw std::invalid_argument("chart '" + c.title + "': nothing to draw");
    if (x1 <= x0) x1 = x0 + 1.0;
    if (y1 <= y0) y1 = y0 + 1.0;
    const double ypad = 0.06 * (y1 - y0), xpad = 0.02 * (x1 - x0);
    x0 -= xpad, x1 += xpad, y0 -= ypad, y1 += ypad;

    Canvas canvas(path, c.width_pt, c.height_pt, c.png_pixels_per_point);
    {
        PlotStream ps(canvas, {0.0, 0.0, c.width_pt, c.height_pt}, 0.8);
        plstream& pls = *ps;
        const double top =
            40.0 + 13.0 * static_cast<double>(c.notes.size());  // title, then the notes
        const CanvasBox frame{72.0, top, c.width_pt - 72.0 - 24.0, c.height_pt - top - 52.0};
        const auto vp = ps.viewport_of(frame);
        pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
        pls.wind(x0, x1, y0, y1);
        pls.col0(internal::kLightGrey);
        pls.width(0.5);
        pls.box(c.log_x ? "gl" : "g", 0.0, 0, c.log_y ? "gl" : "g", 0.0, 0);
        pls.width(1.0);
        pls.col0(internal::kBlack);
        pls.box(c.log_x ? "bcnstl" : "bcnst", 0.0, 0, c.log_y ? "bcnstvl" : "bcnstv", 0.0, 0);
        pls.lab(c.x_label.c_str(), c.y_label.c_str(), "");
        pls.schr(0.0, 1.0);
        pls.mtex("t", 1.5 + 1.6 * static_cast<double>(c.notes.size()), 0.5, 0.5, c.title.c_str());
        pls.schr(0.0, 0.8);

        for (const auto& mk : c.markers) {
            if (c.log_x && mk.x <= 0.0) continue;
            const PLFLT xm = c.log_x ? std::log10(mk.x) : mk.x;
            const PLFLT xs[2] = {xm, xm}, ys[2] = {y0, y1};
            pls.col0(internal::kGreen);
            pls.lsty(3);
            pls.line(2, xs, ys);
            pls.lsty(1);
            pls.ptex(xm + 0.01 * (x1 - x0), y0 + 0.04 * (y1 - y0), 1.0, 0.0, 0.0, mk.label.c_str());
        }
        std::vector<const char*> text;
        std::vector<PLINT> opts, colours, styles, symbols_colour;
        std::vector<PLFLT> widths, scales;
        std::vector<PLINT> symbol_numbers;
        std::vector<const char*> symbols;
        for (std::size_t k = 0; k < c.series.size(); ++k) {
            const ChartSeries& s = c.series[k];
            const Mapped& m = mapped[k];
            const PLINT col = colour_index(s.colour);
            pls.col0(col);
            if (is_points(s.style)) {
                if (s.style == SeriesStyle::PointsWithErrors) {
                    pls.width(0.8);
                    pls.erry(static_cast<PLINT>(m.x.size()), m.x.data(), m.lo.data(), m.hi.data());
                }
                pls.width(1.0);
                pls.string(static_cast<PLINT>(m.x.size()), m.x.data(), m.y.data(), "•");
            } else if (m.x.size() >= 2) {
                pls.lsty(line_style(s.style));
                pls.width(1.6);
                pls.line(static_cast<PLINT>(m.x.size()), m.x.data(), m.y.data());
                pls.lsty(1);
                pls.width(1.0);
            }
            if (s.label.empty()) continue;
            text.push_back(s.label.c_str());
            opts.push_back(is_points(s.style) ? PL_LEGEND_SYMBOL : PL_LEGEND_LINE);
            colours.push_back(col);
            styles.push_back(line_style(s.style));
            widths.push_back(1.6);
            scales.push_back(1.0);
            symbol_numbers.push_back(1);
            symbols.push_back("•");
        }
        pls.col0(internal::kBlack);
        for (std::size_t i = 0; i < c.notes.size(); ++i) {
            pls.mtex("t", 0.6 + 1.6 * static_cast<double>(c.notes.size() - 1 - i), 0.0, 0.0,
                     c.notes[i].c_str());
        }
        if (!text.empty()) {
            PLFLT lw = 0.0, lh = 0.0;
            const auto n = static_cast<PLINT>(text.size());
            pls.legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX,
                       PL_POSITION_RIGHT | PL_POSITION_TOP | PL_POSITION_INSIDE, 0.02, 0.03, 0.08,
                       internal::kBackground, internal::kBlack, 1, 0, 0, n, opts.data(), 1.0, 0.85,
                       2.0, 0.0, colours.data(), text.data(), nullptr, nullptr, nullptr, nullptr,
                       colours.data(), styles.data(), widths.data(), colours.data(), scales.data(),
                       symbol_numbers.data(), symbols.data());
        }
    }
    canvas.finish();
}

}  // namespace granpipe::render
