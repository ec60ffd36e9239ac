#include "render/pipe_snapshot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "render/canvas.hpp"
#include "render/colour_map.hpp"
#include "render/internal_decade_scale.hpp"
#include "render/internal_grain_painter.hpp"
#include "render/internal_plot_stream.hpp"

namespace granpipe::render {

namespace {

using internal::CanvasBox;
using internal::PipeWindow;
using internal::PlotStream;

void check_pipe(const PipeGeometry& pipe) {
    if (!(pipe.length_m > 0.0) || !(pipe.diameter_m > 0.0)) {
        throw std::invalid_argument("pipe drawing: length and diameter must be positive");
    }
}

/// y extent of the drawing: all grains (wall grains included) plus a small margin.
std::pair<double, double> y_extent(const ParticleTable& particles, const PipeGeometry& pipe) {
    double lo = 0.0;
    double hi = pipe.diameter_m;
    for (const ParticleRecord& p : particles) {
        lo = std::min(lo, p.y - p.radius);
        hi = std::max(hi, p.y + p.radius);
    }
    const double margin = 0.02 * pipe.diameter_m;
    return {lo - margin, hi + margin};
}

/// A vertical colour bar for vx just right of the canvas rectangle `beside`
/// (x_length is relative to that rectangle's width).
void speed_colour_bar(PlotStream& ps, CanvasBox beside, SpeedScale speed, double bar_width_pt) {
    plstream& pls = *ps;
    ps.use_colour_map(speed_colour_map());
    const auto vp = ps.viewport_of(beside);
    pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
    pls.wind(0.0, 1.0, 0.0, 1.0);
    PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
    // Slow runs: the power of ten goes into the label, not beside the bar.
    const internal::DecadeScale decade =
        internal::decade_scale_for(std::max(std::fabs(speed.min_m_s), std::fabs(speed.max_m_s)));
    const std::string label = decade.label("v#dx#u (m/s)");
    const char* labels[] = {label.c_str()};
    const char* axis_opts[] = {"bcvmt"};
    PLFLT ticks[] = {0.0};
    PLINT sub_ticks[] = {0};
    const std::vector<PLFLT> range =
        internal::colour_bar_values(decade.apply(speed.min_m_s), decade.apply(speed.max_m_s));
    PLINT n_values[] = {static_cast<PLINT>(range.size())};
    const PLFLT* values[] = {range.data()};
    PLFLT w = 0.0;
    PLFLT h = 0.0;
    pls.colorbar(&w, &h, PL_COLORBAR_IMAGE,
                 PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT,
                 12.0 / beside.width, 0.0, bar_width_pt / beside.width, 1.0, internal::kBackground,
                 internal::kBlack, 1, 0.0, 0.0, 0, 0.0, 1, label_opts, labels, 1, axis_opts, ticks,
                 sub_ticks, n_values, values);
}

/// " (t = 1.25 s)", or "" when the time is not given.
std::string time_text(double time_s) {
    return std::isnan(time_s) ? std::string() : fmt::format(" (t = {:.4g} s)", time_s);
}

}  // namespace

SpeedScale widen_speed_range(SpeedScale so_far, const ParticleTable& particles) {
    for (const ParticleRecord& p : particles) {
        if (p.fixed || !std::isfinite(p.vx)) continue;
        if (!(p.vx >= so_far.min_m_s)) so_far.min_m_s = p.vx;  // also NaN so far
        if (!(p.vx <= so_far.max_m_s)) so_far.max_m_s = p.vx;
    }
    return so_far;
}

SpeedScale speed_scale_from_range(SpeedScale moving, SpeedScale requested) {
    double lo = moving.min_m_s;
    double hi = moving.max_m_s;
    if (std::isnan(lo) || std::isnan(hi)) {
        lo = 0.0;
        hi = 1.0;
    }
    SpeedScale s{std::isnan(requested.min_m_s) ? lo : requested.min_m_s,
                 std::isnan(requested.max_m_s) ? hi : requested.max_m_s};
    if (!(s.max_m_s > s.min_m_s)) {
        const double pad = std::max(0.05, 0.05 * std::fabs(s.min_m_s));
        s.min_m_s -= pad;
        s.max_m_s += pad;
    }
    return s;
}

SpeedScale speed_scale_of(const ParticleTable& particles, SpeedScale requested) {
    return speed_scale_from_range(widen_speed_range({}, particles), requested);
}

void render_pipe_snapshot(const ParticleTable& particles, std::int64_t step,
                          const PipeGeometry& pipe, const std::filesystem::path& path,
                          const SnapshotOptions& options) {
    check_pipe(pipe);
    const double strip_m =
        options.strip_length_m > 0.0 ? options.strip_length_m : pipe.length_m / 6.0;
    const int strips = std::max(1, static_cast<int>(std::ceil(pipe.length_m / strip_m - 1e-9)));
    const SpeedScale speed = speed_scale_of(particles, options.speed);
    const auto [y0, y1] = y_extent(particles, pipe);

    const double left = 40.0;
    const double right = 100.0;  // colour bar
    const double header = 56.0;
    const double gap = 30.0;  // below each strip, for the x labels
    const double strip_w = options.width_pt - left - right;
    const double scale = strip_w / strip_m;
    const double strip_h = (y1 - y0) * scale;
    const double height = header + strips * (strip_h + gap) + 16.0;

    Canvas canvas(path, options.width_pt, height, options.png_pixels_per_point);
    cairo_t* cr = canvas.context();
    std::vector<PipeWindow> windows;
    for (int k = 0; k < strips; ++k) {
        const double xa = k * strip_m;
        const double xb = std::min(pipe.length_m, xa + strip_m);
        const CanvasBox box{left, header + k * (strip_h + gap), (xb - xa) * scale, strip_h};
        windows.push_back({xa, xb, y0, y1, box});
        internal::paint_grains(cr, particles, pipe.length_m, windows.back(), speed);
    }
    internal::paint_gravity_arrow(cr, left, 0.62 * header, 60.0, 16.0);
    {
        PlotStream ps(canvas, {0.0, 0.0, options.width_pt, height}, 0.8);
        plstream& pls = *ps;
        pls.col0(internal::kBlack);
        pls.sxax(5, 2);
        for (const PipeWindow& w : windows) {
            const auto vp = ps.viewport_of(w.box);
            pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
            pls.wind(w.x0, w.x1, w.y0, w.y1);
            pls.box("bcnst", 0.0, 0, "bc", 0.0, 0);
        }
        pls.vpor(0.0, 1.0, 0.0, 1.0);
        pls.wind(0.0, 1.0, 0.0, 1.0);
        const std::string title = fmt::format(
            "Pipe at step {}{}:  L = {:g} m, D = {:g} m, folded into {} strips of {:.3g} m (x in "
            "m)",
            step, time_text(options.time_s), pipe.length_m, pipe.diameter_m, strips, strip_m);
        pls.mtex("t", -1.8, 0.5, 0.5, title.c_str());
        const CanvasBox all_strips{left, header, strip_w, strips * (strip_h + gap) - gap};
        speed_colour_bar(ps, all_strips, speed, 14.0);
    }
    canvas.finish();
}

void render_pipe_enlargement(const ParticleTable& particles, std::int64_t step,
                             const PipeGeometry& pipe, double x_min_m, double x_max_m,
                             const std::filesystem::path& path, const EnlargementOptions& options) {
    check_pipe(pipe);
    if (!(x_max_m > x_min_m))
        throw std::invalid_argument("pipe enlargement: x_max_m must exceed x_min_m");
    const SpeedScale speed = speed_scale_of(particles, options.speed);
    const auto [y0, y1] = y_extent(particles, pipe);

    const double left = 64.0;
    const double right = 110.0;  // colour bar
    const double top = 44.0;
    const double bottom = 48.0;
    const double frame_w = options.width_pt - left - right;
    const double scale = frame_w / (x_max_m - x_min_m);
    const double frame_h = (y1 - y0) * scale;
    const double height = top + frame_h + bottom;

    Canvas canvas(path, options.width_pt, height, options.png_pixels_per_point);
    const PipeWindow window{x_min_m, x_max_m, y0, y1, {left, top, frame_w, frame_h}};
    internal::paint_grains(canvas.context(), particles, pipe.length_m, window, speed);
    internal::paint_gravity_arrow(canvas.context(), left, 0.5 * top, 60.0, 16.0);
    {
        PlotStream ps(canvas, {0.0, 0.0, options.width_pt, height}, 0.8);
        plstream& pls = *ps;
        const auto vp = ps.viewport_of(window.box);
        pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
        pls.wind(x_min_m, x_max_m, y0, y1);
        pls.col0(internal::kBlack);
        pls.sxax(5, 0);
        pls.syax(5, 0);
        pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
        pls.lab("x (m)", "y (m)", "");
        pls.mtex("t", 1.4, 1.0, 1.0,
                 fmt::format("Enlargement of the pipe, step {}{}", step, time_text(options.time_s))
                     .c_str());
        speed_colour_bar(ps, window.box, speed, 14.0);
    }
    canvas.finish();
}

}  // namespace granpipe::render
