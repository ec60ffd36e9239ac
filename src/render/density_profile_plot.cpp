#include "render/density_profile_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <vector>

#include "render/canvas.hpp"
#include "render/internal_plot_stream.hpp"

namespace granpipe::render {

void render_density_profile(const DensitySeries& field, std::size_t row,
                            const std::filesystem::path& path, const DensityProfileOptions& o) {
    validate(field);
    if (row >= field.phi.size()) {
        throw std::out_of_range(
            fmt::format("density profile: row {} of {}", row, field.phi.size()));
    }
    const std::vector<double>& phi = field.phi[row];
    // A step curve: each bin is flat over its width.
    std::vector<PLFLT> x;
    std::vector<PLFLT> y;
    for (std::size_t k = 0; k < phi.size(); ++k) {
        x.push_back(static_cast<double>(k) * field.bin_width_m);
        x.push_back(static_cast<double>(k + 1) * field.bin_width_m);
        y.push_back(phi[k]);
        y.push_back(phi[k]);
    }
    const double mean =
        std::accumulate(phi.begin(), phi.end(), 0.0) / static_cast<double>(phi.size());
    const double x_end = static_cast<double>(phi.size()) * field.bin_width_m;
    const double y_top = std::max(o.phi_max, 1.05 * *std::max_element(phi.begin(), phi.end()));

    Canvas canvas(path, o.width_pt, o.height_pt, o.png_pixels_per_point);
    {
        internal::PlotStream ps(canvas, {0.0, 0.0, o.width_pt, o.height_pt}, 0.8);
        plstream& pls = *ps;
        const auto vp =
            ps.viewport_of({64.0, 36.0, o.width_pt - 64.0 - 24.0, o.height_pt - 36.0 - 50.0});
        pls.vpor(vp.xmin, vp.xmax, vp.ymin, vp.ymax);
        pls.wind(0.0, x_end, 0.0, y_top);
        pls.col0(internal::kLightGrey);
        pls.box("g", 0.0, 0, "g", 0.0, 0);
        pls.col0(internal::kBlack);
        pls.box("bcnst", 0.0, 0, "bcnstv", 0.0, 0);
        pls.lab("x (m)      gravity →", "area fraction #gf", "");
        // The mean goes into the title: written beside its line it sat on the curve.
        const std::string when =
            row < field.time_s.size() ? fmt::format(" (t = {:.4g} s)", field.time_s[row]) : "";
        pls.schr(0.0, 1.0);
        pls.mtex("t", 1.2, 0.5, 0.5,
                 fmt::format("Density profile at step {}{}; dashed: mean #gf = {:.3f}",
                             field.step[row], when, mean)
                     .c_str());
        pls.schr(0.0, 0.8);
        pls.col0(internal::kBlue);
        pls.width(1.5);
        pls.line(static_cast<PLINT>(x.size()), x.data(), y.data());
        const PLFLT mx[2] = {0.0, x_end};
        const PLFLT my[2] = {mean, mean};
        pls.col0(internal::kGrey);
        pls.lsty(2);
        pls.width(1.0);
        pls.line(2, mx, my);
        pls.lsty(1);
    }
    canvas.finish();
}

}  // namespace granpipe::render
