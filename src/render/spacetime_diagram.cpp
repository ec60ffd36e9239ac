#include "render/spacetime_diagram.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <vector>

#include "render/canvas.hpp"
#include "render/colour_map.hpp"
#include "render/internal_plot_stream.hpp"

namespace granpipe::render {

namespace {

/// Seconds per step from the samples' times (0 when they are not given).
double seconds_per_step(const DensityField& f) {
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

struct FrameAxis {
    double x0_m;  ///< world x of the left edge of bin 0, m
    std::string label;
};

void render_diagram(const DensityField& field, const FrameAxis& axis, const std::string& title,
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
    std::vector<std::vector<PLFLT>> data(bins, std::vector<PLFLT>(rows));
    double zmin = 0.0;
    double zmax = o.phi_max;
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
        const CanvasBox frame{78.0, 40.0, o.width_pt - 78.0 - right, o.height_pt - 40.0 - 52.0};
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
        // Everything is drawn: values outside [0, phi_max] are clamped to white/black.
        pls.imagefr(columns.data(), static_cast<PLINT>(bins), static_cast<PLINT>(rows), xa, xb, ya,
                    yb, zmin, zmax, 0.0, o.phi_max, grid_transform, &grid);
        pls.sxax(6, 0);
        pls.syax(7, 0);
        pls.col0(internal::kBlack);
        pls.box("bcnst", 0.0, 0, time_axis ? "bnstv" : "bcnstv", 0.0, 0);
        pls.lab(axis.label.c_str(), "", "");
        pls.mtex("l", 7.0, 0.5, 0.5, "time step");  // clear of six-digit tick labels
        pls.schr(0.0, 1.0);
        pls.mtex("t", 1.2, 0.5, 0.5, title.c_str());
        pls.schr(0.0, 0.8);
        if (time_axis) {
            pls.wind(xa, xb, ya * dt, yb * dt);
            pls.box("", 0.0, 0, "cmstv", 0.0, 0);
            pls.mtex("r", 4.2, 0.5, 0.5, "t (s)");
        }

        PLINT label_opts[] = {PL_COLORBAR_LABEL_RIGHT};
        const char* labels[] = {"area fraction #gf"};
        const char* axis_opts[] = {"bcvtm"};
        PLFLT ticks[] = {0.0};
        PLINT sub_ticks[] = {0};
        PLINT n_values[] = {2};
        const PLFLT range[] = {0.0, o.phi_max};
        const PLFLT* values[] = {range};
        PLFLT bar_w = 0.0;
        PLFLT bar_h = 0.0;
        pls.colorbar(&bar_w, &bar_h, PL_COLORBAR_GRADIENT,
                     PL_POSITION_RIGHT | PL_POSITION_OUTSIDE | PL_POSITION_VIEWPORT,
                     time_axis ? 0.11 : 0.03, 0.0, 0.025, 1.0, internal::kBackground,
                     internal::kBlack, 1, 0.0, 0.0, 0, 0.0, 1, label_opts, labels, 1, axis_opts,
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

void render_spacetime_lab(const DensityField& field, const std::filesystem::path& path,
                          const SpaceTimeOptions& options) {
    validate(field);
    const std::string title =
        options.title.empty() ? "Density along the pipe, lab frame" : options.title;
    render_diagram(field, {0.0, x_label(options, "x")}, title, path, options);
}

void render_spacetime_comoving(const DensityField& field, const std::filesystem::path& path,
                               const SpaceTimeOptions& options) {
    const DensityField comoving = to_comoving_frame(field);
    const std::string title =
        options.title.empty() ? "Density along the pipe, frame co-moving with the centre of mass"
                              : options.title;
    render_diagram(comoving, {-0.5 * field.pipe_length_m(), x_label(options, "(x − x#dcom#u)")},
                   title, path, options);
}

}  // namespace granpipe::render
