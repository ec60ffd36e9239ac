#include "render/analysis_plots.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "render/canvas.hpp"
#include "render/internal_decade_scale.hpp"
#include "render/internal_plot_stream.hpp"

namespace granpipe::render {

namespace {

using internal::CanvasBox;
using internal::DecadeScale;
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

/// How data values become axis coordinates: log10 on a log axis, else divided by the
/// axis's power of ten (written into its label instead of PLplot's floating multiplier).
struct AxisMap {
    bool log = false;
    DecadeScale scale;
    bool drawable(double v) const { return std::isfinite(v) && (!log || v > 0.0); }
    double operator()(double v) const { return log ? std::log10(v) : scale.apply(v); }
};

AxisMap axis_map(bool log, double max_abs) {
    return {log, log ? DecadeScale{} : internal::decade_scale_for(max_abs)};
}

struct Mapped {
    std::vector<PLFLT> x, y, lo, hi;
};

// The drawable points of a series in axis coordinates.
Mapped map_series(const AxisMap& ax, const AxisMap& ay, const ChartSeries& s) {
    Mapped m;
    for (std::size_t i = 0; i < s.x.size(); ++i) {
        const double x = s.x[i], y = s.y[i];
        if (!ax.drawable(x) || !ay.drawable(y)) continue;
        m.x.push_back(ax(x));
        m.y.push_back(ay(y));
        const double e = i < s.y_error.size() && std::isfinite(s.y_error[i]) ? s.y_error[i] : 0.0;
        m.lo.push_back(y - e > 0.0 || !ay.log ? ay(y - e) : m.y.back() - 1.0);
        m.hi.push_back(ay(y + e));
    }
    return m;
}

/// Largest magnitude of the drawable values of every series along one axis.
double max_abs_of(const Chart& c, bool along_x) {
    double m = 0.0;
    for (const auto& s : c.series) {
        const auto& v = along_x ? s.x : s.y;
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (!std::isfinite(v[i])) continue;
            const double e = !along_x && i < s.y_error.size() && std::isfinite(s.y_error[i])
                                 ? std::fabs(s.y_error[i])
                                 : 0.0;
            m = std::max(m, std::fabs(v[i]) + e);
        }
    }
    return m;
}

/// A log axis shows at least two labelled decades: a range holding fewer decade ticks is
/// widened to whole decades, so the reader can tell its scale.
void widen_to_decades(double& lo, double& hi) {
    if (std::floor(hi) - std::ceil(lo) >= 1.0) return;
    lo = std::floor(lo);
    hi = std::ceil(hi);
    if (hi - lo < 1.0) hi = lo + 1.0;
}

struct Range {
    double x0, x1, y0, y1;
};

Range data_range(const Chart& c, const std::vector<Mapped>& mapped) {
    Range r{std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
            std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
    for (std::size_t k = 0; k < mapped.size(); ++k) {
        const Mapped& m = mapped[k];
        const bool points = is_points(c.series[k].style);
        for (std::size_t i = 0; i < m.x.size(); ++i) {
            r.x0 = std::min(r.x0, m.x[i]);
            r.x1 = std::max(r.x1, m.x[i]);
            r.y0 = std::min(r.y0, points ? m.lo[i] : m.y[i]);
            r.y1 = std::max(r.y1, points ? m.hi[i] : m.y[i]);
        }
    }
    if (!std::isfinite(r.x0))
        throw std::invalid_argument("chart '" + c.title + "': nothing to draw");
    if (r.x1 <= r.x0) r.x1 = r.x0 + 1.0;
    if (r.y1 <= r.y0) r.y1 = r.y0 + 1.0;
    const double ypad = 0.06 * (r.y1 - r.y0), xpad = 0.02 * (r.x1 - r.x0);
    r.x0 -= xpad, r.x1 += xpad, r.y0 -= ypad, r.y1 += ypad;
    if (c.log_y) widen_to_decades(r.y0, r.y1);
    return r;
}

/// Vertical marker lines; a label sits right of its line, or left of it near the right
/// edge, so it is never cut off by the frame.
void draw_markers(plstream& pls, const Chart& c, const AxisMap& ax, const Range& r) {
    for (const auto& mk : c.markers) {
        if (!ax.drawable(mk.x)) continue;
        const PLFLT xm = ax(mk.x);
        const PLFLT xs[2] = {xm, xm}, ys[2] = {r.y0, r.y1};
        pls.col0(internal::kGreen);
        pls.lsty(3);
        pls.line(2, xs, ys);
        pls.lsty(1);
        const bool near_right = xm > r.x0 + 0.8 * (r.x1 - r.x0);
        const double dx = 0.01 * (r.x1 - r.x0);
        pls.ptex(near_right ? xm - dx : xm + dx, r.y0 + 0.04 * (r.y1 - r.y0), 1.0, 0.0,
                 near_right ? 1.0 : 0.0, mk.label.c_str());
    }
}

/// The legend's layout below the plot: entries in rows of `columns`.
struct LegendLayout {
    std::size_t entries = 0, columns = 1, rows = 0;
};

LegendLayout legend_layout(const Chart& c, double frame_width_pt) {
    LegendLayout l;
    std::size_t longest = 0;
    for (const auto& s : c.series) {
        if (s.label.empty()) continue;
        ++l.entries;
        longest = std::max(longest, s.label.size());
    }
    if (l.entries == 0) return l;
    // As many columns (up to 3) as fit the frame's width: about 7 pt a character of
    // legend text, plus the sample line.
    const double column_pt = 7.0 * static_cast<double>(longest) + 50.0;
    const auto fit =
        static_cast<std::size_t>(std::max(1.0, std::floor(frame_width_pt / column_pt)));
    l.columns = std::min({l.entries, fit, std::size_t{3}});
    l.rows = (l.entries + l.columns - 1) / l.columns;
    return l;
}

constexpr double kLegendRowPt = 15.0;

void draw_series_and_legend(plstream& pls, const Chart& c, const std::vector<Mapped>& mapped,
                            const LegendLayout& layout, double frame_height_pt) {
    std::vector<const char*> text;
    std::vector<PLINT> opts, colours, styles, symbol_numbers;
    std::vector<PLFLT> widths, scales;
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
    if (text.empty()) return;
    // Below the x axis label, outside the data.
    const double below = 40.0 / frame_height_pt;
    PLFLT lw = 0.0, lh = 0.0;
    pls.legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | PL_LEGEND_ROW_MAJOR,
               PL_POSITION_BOTTOM | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.0, below, 0.06,
               internal::kBackground, internal::kBlack, 1, static_cast<PLINT>(layout.rows),
               static_cast<PLINT>(layout.columns), static_cast<PLINT>(text.size()), opts.data(),
               1.0, 0.85, 2.0, 0.0, colours.data(), text.data(), nullptr, nullptr, nullptr, nullptr,
               colours.data(), styles.data(), widths.data(), colours.data(), scales.data(),
               symbol_numbers.data(), symbols.data());
}

}  // namespace

void render_chart(const Chart& c, const std::filesystem::path& path) {
    for (const auto& s : c.series) {
        if (s.x.size() != s.y.size())
            throw std::invalid_argument("chart '" + c.title + "': x and y differ in length");
    }
    const AxisMap ax = axis_map(c.log_x, max_abs_of(c, true));
    const AxisMap ay = axis_map(c.log_y, max_abs_of(c, false));
    std::vector<Mapped> mapped;
    for (const auto& s : c.series) mapped.push_back(map_series(ax, ay, s));
    const Range r = data_range(c, mapped);

    const double frame_width_pt = c.width_pt - 72.0 - 24.0;
    const LegendLayout legend = legend_layout(c, frame_width_pt);
    const double legend_pt =
        legend.rows > 0 ? 12.0 + kLegendRowPt * static_cast<double>(legend.rows) : 0.0;
    const double height = c.height_pt + legend_pt;
    Canvas canvas(path, c.width_pt, height, c.png_pixels_per_point);
    {
        PlotStream ps(canvas, {0.0, 0.0, c.width_pt, height}, 0.8);
        plstream& pls = *ps;
        const auto n_notes = static_cast<double>(c.notes.size());
        const double top = 50.0 + 13.0 * n_notes;  // title, the notes, clear of a tick label
        const CanvasBox frame{72.0, top, frame_width_pt, c.height_pt - top - 52.0};
        const auto vp = ps.viewport_of(frame);
        pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
        pls.wind(r.x0, r.x1, r.y0, r.y1);
        pls.col0(internal::kLightGrey);
        pls.width(0.5);
        pls.box(c.log_x ? "gl" : "g", 0.0, 0, c.log_y ? "gl" : "g", 0.0, 0);
        pls.width(1.0);
        pls.col0(internal::kBlack);
        pls.box(c.log_x ? "bcnstl" : "bcnst", 0.0, 0, c.log_y ? "bcnstvl" : "bcnstv", 0.0, 0);
        pls.lab(ax.scale.label(c.x_label).c_str(), ay.scale.label(c.y_label).c_str(), "");
        pls.schr(0.0, 1.0);
        pls.mtex("t", 2.6 + 1.6 * n_notes, 0.5, 0.5, c.title.c_str());
        pls.schr(0.0, 0.8);
        draw_markers(pls, c, ax, r);
        draw_series_and_legend(pls, c, mapped, legend, frame.height);
        pls.col0(internal::kBlack);
        for (std::size_t i = 0; i < c.notes.size(); ++i) {
            pls.mtex("t", 1.6 + 1.6 * (n_notes - 1.0 - static_cast<double>(i)), 0.0, 0.0,
                     c.notes[i].c_str());
        }
    }
    canvas.finish();
}

}  // namespace granpipe::render
