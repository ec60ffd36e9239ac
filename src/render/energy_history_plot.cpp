#include "render/energy_history_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "render/canvas.hpp"
#include "render/internal_decade_scale.hpp"
#include "render/internal_plot_stream.hpp"

namespace granpipe::render {

namespace {

using internal::CanvasBox;
using internal::PlotStream;

void validate(const EnergyHistory& h) {
    if (h.step.empty()) throw std::invalid_argument("energy history: no samples");
    if (h.kinetic_J.size() != h.step.size()) {
        throw std::invalid_argument("energy history: kinetic_J and step differ in length");
    }
    if (!h.rotational_J.empty() && h.rotational_J.size() != h.step.size()) {
        throw std::invalid_argument("energy history: rotational_J and step differ in length");
    }
    if (!(h.dt_s > 0.0)) throw std::invalid_argument("energy history: dt_s must be positive");
}

// 1e-05 -> "10#u-5#d", 2.5e-05 -> "2.5×10#u-5#d" (PLplot text escapes).
std::string plplot_number(double v) {
    if (v == 0.0) return "0";
    const int e = static_cast<int>(std::floor(std::log10(std::fabs(v))));
    if (e >= -2 && e <= 3) return fmt::format("{:g}", v);
    const double m = v / std::pow(10.0, e);
    if (std::fabs(m - 1.0) < 1e-9) return fmt::format("10#u{}#d", e);
    return fmt::format("{:g}×10#u{}#d", m, e);
}

double free_fall_energy(const EnergyHistory& h, double step) {
    const double t = step * h.dt_s;
    return 0.5 * h.total_grain_mass_kg * (h.gravity_m_s2 * t) * (h.gravity_m_s2 * t);
}

struct Curve {
    std::vector<PLFLT> x;
    std::vector<PLFLT> y;
};

// Draws y(x) in the current window; on a log panel the non-positive samples are left
// out and the line is broken there rather than joined across the gap.
void draw_curve(plstream& pls, const std::vector<PLFLT>& x, const std::vector<double>& y,
                bool log_y, const internal::DecadeScale& scale) {
    Curve run;
    auto flush = [&] {
        if (run.x.size() >= 2)
            pls.line(static_cast<PLINT>(run.x.size()), run.x.data(), run.y.data());
        run.x.clear();
        run.y.clear();
    };
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (log_y && !(y[i] > 0.0)) {
            flush();
            continue;
        }
        run.x.push_back(x[i]);
        run.y.push_back(log_y ? std::log10(y[i]) : scale.apply(y[i]));
    }
    flush();
}

struct Panel {
    bool log_y;
    CanvasBox frame;  // the axes box on the canvas
};

void draw_panel(PlotStream& ps, const EnergyHistory& h, const Panel& panel) {
    plstream& pls = *ps;
    const double s0 = static_cast<double>(h.step.front());
    const double s1 = std::max(static_cast<double>(h.step.back()), s0 + 1.0);
    std::vector<PLFLT> x(h.step.begin(), h.step.end());

    double ymax = 0.0;
    double ymin_pos = std::numeric_limits<double>::infinity();
    auto scan = [&](const std::vector<double>& v) {
        for (double e : v) {
            if (!std::isfinite(e)) continue;
            ymax = std::max(ymax, e);
            if (e > 0.0) ymin_pos = std::min(ymin_pos, e);
        }
    };
    scan(h.kinetic_J);
    scan(h.rotational_J);
    if (!(ymax > 0.0)) ymax = 1.0;
    if (!std::isfinite(ymin_pos)) ymin_pos = ymax * 1e-6;

    // The linear axis carries its power of ten in its label: "energy (10^-3 J)".
    const internal::DecadeScale scale =
        panel.log_y ? internal::DecadeScale{} : internal::decade_scale_for(1.15 * ymax);
    PLFLT y0 = 0.0;
    PLFLT y1 = scale.apply(1.15 * ymax);
    if (panel.log_y) {
        y0 = std::floor(std::log10(ymin_pos));
        y1 = std::ceil(std::log10(ymax) + 0.3);
        y0 = std::max(y0, y1 - 7.0);  // keep the decades readable
    }
    const auto vp = ps.viewport_of(panel.frame);
    pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
    pls.wind(s0, s1, y0, y1);

    pls.sxax(7, 0);  // plain step numbers, no "(x10^5)"
    pls.syax(5, 0);
    pls.col0(internal::kLightGrey);
    pls.width(0.5);
    pls.box("g", 0.0, 0, "g", 0.0, 0);
    pls.width(1.0);
    pls.col0(internal::kBlack);
    pls.box("bcnst", 0.0, 0, panel.log_y ? "bcnstvl" : "bcnstv", 0.0, 0);

    if (h.transition_step) {
        const PLFLT xs[2] = {static_cast<PLFLT>(*h.transition_step),
                             static_cast<PLFLT>(*h.transition_step)};
        const PLFLT ys[2] = {y0, y1};
        pls.col0(internal::kGreen);
        pls.lsty(3);
        pls.width(1.2);
        pls.line(2, xs, ys);
        pls.lsty(1);
        // Upright, just left of the line near the axis: before the transition the energies
        // there are still far below the free-fall curve's top.
        pls.ptex(xs[0] - 0.025 * (s1 - s0), y0 + 0.04 * (y1 - y0), 0.0, 1.0, 0.0, "transition");
    }
    const bool have_free_fall = h.total_grain_mass_kg > 0.0;
    if (have_free_fall) {
        std::vector<PLFLT> fx(400);
        std::vector<double> fy(400);
        for (std::size_t i = 0; i < fx.size(); ++i) {
            fx[i] = s0 + (s1 - s0) * static_cast<double>(i) / static_cast<double>(fx.size() - 1);
            fy[i] = free_fall_energy(h, fx[i]);
        }
        pls.col0(internal::kBlack);
        pls.lsty(2);
        pls.width(1.2);
        draw_curve(pls, fx, fy, panel.log_y, scale);
        pls.lsty(1);
    }
    pls.width(1.8);
    pls.col0(internal::kBlue);
    draw_curve(pls, x, h.kinetic_J, panel.log_y, scale);
    if (!h.rotational_J.empty()) {
        pls.col0(internal::kRed);
        draw_curve(pls, x, h.rotational_J, panel.log_y, scale);
    }
    pls.width(1.0);
    pls.col0(internal::kBlack);
    pls.lab("time step", panel.log_y ? "energy (J), log scale" : scale.label("energy (J)").c_str(),
            "");

    // Secondary axis on top: physical time t = step dt.
    pls.wind(s0 * h.dt_s, s1 * h.dt_s, y0, y1);
    pls.box("cmst", 0.0, 0, "", 0.0, 0);
    pls.mtex("t", 3.0, 0.5, 0.5,
             fmt::format("t (s)    [t = step × dt, dt = {} s]", plplot_number(h.dt_s)).c_str());
}

/// The legend, in one row below the panel just drawn (outside it, where no curve runs).
void draw_legend(plstream& pls, const EnergyHistory& h, double below_frame_pt,
                 double frame_height_pt) {
    std::vector<const char*> text{"E#dk#u  translational", "E#dr#u  rotational",
                                  "M (g t)#u2#d/2  free fall"};
    std::vector<PLINT> colours{internal::kBlue, internal::kRed, internal::kBlack};
    std::vector<PLINT> styles{1, 1, 2};
    std::vector<PLFLT> widths{1.8, 1.8, 1.2};
    auto drop = [&](std::size_t i) {
        text.erase(text.begin() + static_cast<std::ptrdiff_t>(i));
        colours.erase(colours.begin() + static_cast<std::ptrdiff_t>(i));
        styles.erase(styles.begin() + static_cast<std::ptrdiff_t>(i));
        widths.erase(widths.begin() + static_cast<std::ptrdiff_t>(i));
    };
    if (!(h.total_grain_mass_kg > 0.0)) drop(2);
    if (h.rotational_J.empty()) drop(1);
    const auto n = static_cast<PLINT>(text.size());
    std::vector<PLINT> opts(text.size(), PL_LEGEND_LINE);
    PLFLT lw = 0.0;
    PLFLT lh = 0.0;
    pls.legend(&lw, &lh, PL_LEGEND_BACKGROUND | PL_LEGEND_BOUNDING_BOX | PL_LEGEND_ROW_MAJOR,
               PL_POSITION_BOTTOM | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT, 0.0,
               below_frame_pt / frame_height_pt, 0.045, internal::kBackground, internal::kBlack, 1,
               1, n, n, opts.data(), 0.8, 0.75, 2.0, 0.0, colours.data(), text.data(), nullptr,
               nullptr, nullptr, nullptr, colours.data(), styles.data(), widths.data(), nullptr,
               nullptr, nullptr, nullptr);
}

}  // namespace

void render_energy_history(const EnergyHistory& history, const std::filesystem::path& path,
                           const EnergyPlotOptions& options) {
    validate(history);
    std::vector<bool> panels;
    if (options.linear_panel) panels.push_back(false);
    if (options.log_panel) panels.push_back(true);
    if (panels.empty()) throw std::invalid_argument("energy history: no panel selected");

    const double width = options.width_pt;
    const double panel_height = 0.42 * width;
    const double top = 40.0;            // title, clear of the time axis label below it
    const double margin_top = 48.0;     // secondary axis labels
    const double margin_bottom = 44.0;  // step labels
    const double legend = 36.0;         // one row below the last panel
    const double height =
        top + static_cast<double>(panels.size()) * (margin_top + panel_height + margin_bottom) +
        legend + 8.0;

    Canvas canvas(path, width, height, options.png_pixels_per_point);
    {
        PlotStream ps(canvas, {0.0, 0.0, width, height}, 0.8);
        ps->vpor(0.0, 1.0, 0.0, 1.0);
        ps->wind(0.0, 1.0, 0.0, 1.0);
        ps->schr(0.0, 1.0);
        ps->mtex("t", -2.0, 0.5, 0.5, options.title.c_str());
        ps->schr(0.0, 0.8);
        double y = top;
        for (std::size_t i = 0; i < panels.size(); ++i) {
            const CanvasBox frame{72.0, y + margin_top, width - 72.0 - 36.0, panel_height};
            draw_panel(ps, history, {panels[i], frame});
            y += margin_top + panel_height + margin_bottom;
        }
        draw_legend(*ps, history, margin_bottom + 6.0, panel_height);
    }
    canvas.finish();
}

}  // namespace granpipe::render
