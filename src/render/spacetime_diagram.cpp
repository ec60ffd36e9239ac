#include "render/spacetime_diagram.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "render/canvas.hpp"
#include "render/colour_map.hpp"
#include "render/internal_plot_stream.hpp"

namespace granpipe::render {

namespace {

/// Seconds per step from the samples' times (0 when they are not given).
double seconds_per_step(const DensitySeries& f) {
    if (f.time_s.size() != f.step.size() || f.step.size() < 2) return 0.0;
    const double steps = static_cast<double>(f.step.back() - f.step.front());
    return steps > 0.0 ? (f.time_s.back() - f.time_s.front()) / steps : 0.0;
}

using internal::CanvasBox;
using internal::PlotStream;

/// Cell edges of the image in world coordinates; plimagefr asks for the corner
/// (i, j), 0 <= i <= nx, 0 <= j <= ny.
struct ImageGrid {
    std::vector<double> x_edges;
    std::vector<double> y_edges;
};

void grid_transform(PLFLT i, PLFLT j, PLFLT* tx, PLFLT* ty, PLPointer data) {
    const auto* grid = static_cast<const ImageGrid*>(data);
    const auto ii =
        std::clamp<std::size_t>(static_cast<std::size_t>(i + 0.5), 0, grid->x_edges.size() - 1);
    const auto jj =
        std::clamp<std::size_t>(static_cast<std::size_t>(j + 0.5), 0, grid->y_edges.size() - 1);
    *tx = grid->x_edges[ii];
    *ty = grid->y_edges[jj];
}

/// Rows are drawn as bands around their step, reaching half way to the neighbours.
std::vector<double> row_edges(const std::vector<std::int64_t>& steps) {
    const std::size_t n = steps.size();
    std::vector<double> edges(n + 1);
    if (n == 1) {
        edges[0] = static_cast<double>(steps[0]) - 0.5;
        edges[1] = static_cast<double>(steps[0]) + 0.5;
        return edges;
    }
    for (std::size_t r = 1; r < n; ++r)
        edges[r] = 0.5 * static_cast<double>(steps[r - 1] + steps[r]);
    edges[0] = static_cast<double>(steps[0]) - (edges[1] - static_cast<double>(steps[0]));
    edges[n] =
        static_cast<double>(steps[n - 1]) + (static_cast<double>(steps[n - 1]) - edges[n - 1]);
    return edges;
}

/// The p-th percentile (0..100) of `values` (nearest rank); reorders them.
double percentile(std::vector<double>& values, double p) {
    const auto k =
        static_cast<std::size_t>(std::llround(p / 100.0 * static_cast<double>(values.size() - 1)));
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(k), values.end());
    return values[k];
}

/// The colour bar's label says where its scale comes from.
std::string grey_label(const SpaceTimeOptions& o) {
    if (std::isnan(o.phi_white) || std::isnan(o.phi_black)) {
        return fmt::format("area fraction #gf  (grey scale: {:g}th to {:g}th percentile)",
                           kGreyWhitePercentile, kGreyBlackPercentile);
    }
    return "area fraction #gf";
}

struct FrameAxis {
    double x0_m;  ///< world x of the left edge of bin 0, m
    std::string label;
};

void render_diagram(const DensitySeries& field, const FrameAxis& axis, const std::string& title,
                    const std::filesystem::path& path, const SpaceTimeOptions& o) {
    const std::size_t bins = field.phi.front().size();
    const std::size_t rows = field.phi.size();
    const double unit = o.length_unit_m > 0.0 ? o.length_unit_m : 1.0;

    ImageGrid grid;
    grid.x_edges.resize(bins + 1);
    for (std::size_t k = 0; k <= bins; ++k) {
        grid.x_edges[k] = (axis.x0_m + static_cast<double>(k) * field.bin_width_m) / unit;
    }
    grid.y_edges = row_edges(field.step);

    // plimagefr wants data[x][y].
    const GreyScale grey = grey_scale_of(field, o);
    std::vector<std::vector<PLFLT>> data(bins, std::vector<PLFLT>(rows));
    double zmin = grey.phi_white;
    double zmax = grey.phi_black;
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t k = 0; k < bins; ++k) {
            const double phi = field.phi[r][k];
            data[k][r] = phi;
            zmin = std::min(zmin, phi);
            zmax = std::max(zmax, phi);
        }
    }
    std::vector<const PLFLT*> columns(bins);
    for (std::size_t k = 0; k < bins; ++k) columns[k] = data[k].data();

    Canvas canvas(path, o.width_pt, o.height_pt, o.png_pixels_per_point);
    {
        const double dt = seconds_per_step(field);
        const bool time_axis = dt > 0.0;
        const double right = time_axis ? 150.0 : 100.0;
        const double top = o.subtitle.empty() ? 40.0 : 56.0;
        const CanvasBox frame{78.0, top, o.width_pt - 78.0 - right, o.height_pt - top - 52.0};
        PlotStream ps(canvas, {0.0, 0.0, o.width_pt, o.height_pt}, 0.8);
        plstream& pls = *ps;
        ps.use_colour_map(density_grey_map());
        const auto vp = ps.viewport_of(frame);
        pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
        const double xa = grid.x_edges.front();
        const double xb = grid.x_edges.back();
        const double ya = grid.y_edges.front();
        const double yb = grid.y_edges.back();
        pls.wind(xa, xb, ya, yb);
        // Everything is drawn: values beyond the grey scale are clamped to white/black.
        pls.imagefr(columns.data(), static_cast<PLINT>(bins), static_cast<PLINT>(rows), xa, xb, ya,
                    yb, zmin, zmax, grey.phi_white, grey.phi_black, grid_transform, &grid);
        pls.sxax(6, 0);
        pls.syax(7, 0);
        pls.col0(internal::kBlack);
        pls.box("bcnst", 0.0, 0, time_axis ? "bnstv" : "bcnstv", 0.0, 0);
        pls.lab(axis.label.c_str(), "", "");
        pls.mtex("l", 7.0, 0.5, 0.5, "time step");  // clear of six-digit tick labels
        pls.schr(0.0, 1.0);
        pls.mtex("t", o.subtitle.empty() ? 1.2 : 2.7, 0.5, 0.5, title.c_str());
        pls.schr(0.0, 0.7);
        if (!o.subtitle.empty()) pls.mtex("t", 1.0, 0.5, 0.5, o.subtitle.c_str());
        pls.schr(0.0, 0.8);
        if (time_axis) {
            pls.wind(xa, xb, ya * dt, yb * dt);
            pls.box("", 0.0, 0, "cmstv", 0.0, 0);
            pls.mtex("r", 4.2, 0.5, 0.5, "t (s)");
        }

        // The triangles at the bar's ends stand for the values beyond the scale.
        PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
        const std::string bar_label = grey_label(o);
        const char* labels[] = {bar_label.c_str()};
        const char* axis_opts[] = {"bcvtm"};
        PLFLT ticks[] = {0.0};
        PLINT sub_ticks[] = {0};
        const std::vector<PLFLT> range =
            internal::colour_bar_values(grey.phi_white, grey.phi_black);
        PLINT n_values[] = {static_cast<PLINT>(range.size())};
        const PLFLT* values[] = {range.data()};
        PLFLT bar_w = 0.0;
        PLFLT bar_h = 0.0;
        pls.colorbar(&bar_w, &bar_h, PL_COLORBAR_IMAGE | PL_COLORBAR_CAP_LOW | PL_COLORBAR_CAP_HIGH,
                     PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT,
                     time_axis ? 0.11 : 0.03, 0.0, 0.025, 0.92, internal::kBackground,
                     internal::kBlack, 1, 0.0, 1.0, 0, 0.0, 1, label_opts, labels, 1, axis_opts,
                     ticks, sub_ticks, n_values, values);
    }
    canvas.finish();
}

std::string x_label(const SpaceTimeOptions& o, const char* quantity) {
    const std::string unit = o.length_unit_m > 0.0
                                 ? fmt::format("{} / {}", quantity, o.length_unit_name)
                                 : fmt::format("{} (m)", quantity);
    return unit + "      gravity →";
}

}  // namespace

GreyScale grey_scale_of(const DensitySeries& field, const SpaceTimeOptions& o) {
    validate(field);
    GreyScale g;
    if (std::isnan(o.phi_white) || std::isnan(o.phi_black)) {
        std::vector<double> cells;
        cells.reserve(field.phi.size() * field.phi.front().size());
        for (const auto& row : field.phi)
            for (double phi : row)
                if (std::isfinite(phi)) cells.push_back(phi);
        if (cells.empty()) throw std::invalid_argument("space-time diagram: no finite values");
        g.phi_white = percentile(cells, kGreyWhitePercentile);
        g.phi_black = percentile(cells, kGreyBlackPercentile);
    }
    if (!std::isnan(o.phi_white)) g.phi_white = o.phi_white;
    if (!std::isnan(o.phi_black)) g.phi_black = o.phi_black;
    // A uniform field (the initial lattice) still gets a readable scale.
    constexpr double kMinSpan = 0.01;
    if (!(g.phi_black - g.phi_white >= kMinSpan)) {
        const double mid = 0.5 * (g.phi_white + g.phi_black);
        g.phi_white = mid - 0.5 * kMinSpan;
        g.phi_black = mid + 0.5 * kMinSpan;
    }
    return g;
}

void render_spacetime_lab(const DensitySeries& field, const std::filesystem::path& path,
                          const SpaceTimeOptions& options) {
    validate(field);
    const std::string title =
        options.title.empty() ? "Density along the pipe, lab frame" : options.title;
    render_diagram(field, {0.0, x_label(options, "x")}, title, path, options);
}

void render_spacetime_comoving(const DensitySeries& field, const std::filesystem::path& path,
                               const SpaceTimeOptions& options) {
    const DensitySeries comoving = to_comoving_frame(field);
    const std::string title =
        options.title.empty() ? "Density along the pipe, frame co-moving with the centre of mass"
                              : options.title;
    // Shifts by whole bins keep the values, so the grey scale is the lab frame's.
    render_diagram(comoving, {-0.5 * field.pipe_length_m(), x_label(options, "(x − x#dcom#u)")},
                   title, path, options);
}

void render_spacetime_moving(const DensitySeries& field, double speed_m_s,
                             const std::filesystem::path& path, const SpaceTimeOptions& options) {
    const DensitySeries moving = to_moving_frame(field, constant_speed_frame(field, speed_m_s));
    const std::string title =
        options.title.empty()
            ? fmt::format("Density along the pipe, frame moving at {:.3g} m/s", speed_m_s)
            : options.title;
    render_diagram(moving, {-0.5 * field.pipe_length_m(), x_label(options, "(x − v t)")}, title,
                   path, options);
}

}  // namespace granpipe::render
