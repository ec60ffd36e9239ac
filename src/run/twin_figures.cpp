#include "run/twin_figures.hpp"

#include <fmt/format.h>

#include <cmath>

#include "render/analysis_plots.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;

void draw_twin_figures(const fs::path& dir, const TwinResult& tj, const std::vector<double>& t,
                       const std::vector<double>& d, const EnergySeries& ea, const EnergySeries& eb,
                       const std::string& ext) {
    using render::Chart;
    using render::SeriesColour;
    using render::SeriesStyle;
    fs::create_directories(dir / run_files::kFigures);
    {
        Chart c;
        c.title = "Twin runs: phase-space separation";
        c.x_label = "t (s)";
        c.y_label = "separation d (dimensionless)";
        c.log_y = true;
        c.series.push_back({"d(t)", t, d, {}, SeriesStyle::Line, SeriesColour::Blue});
        const DivergenceFit* f = tj.divergence.get();
        if (f && (f->range_ok || f->t_hi_s > f->t_lo_s)) {
            const double a = f->fit.intercept, b = f->fit.slope;
            std::vector<double> x, y;
            for (int i = 0; i <= 20; ++i) {
                const double q = f->t_lo_s + (f->t_hi_s - f->t_lo_s) * i / 20.0;
                x.push_back(q);
                y.push_back(std::exp(a + b * q));
            }
            c.series.push_back(
                {fmt::format("fit λ = {:.3g} ± {:.2g} /s", f->rate_per_s, f->rate_error_per_s),
                 x,
                 y,
                 {},
                 SeriesStyle::Dashed,
                 SeriesColour::Red});
        }
        c.notes.push_back(fmt::format("ε = {:g} R", tj.epsilon));
        render::render_chart(c, dir / run_files::kFigures / ("twin_separation" + ext));
    }
    {
        Chart c;
        c.title = "Twin runs: energy histories";
        c.x_label = "time step";
        c.y_label = "energy (J)";
        c.log_y = true;
        auto steps = [](const EnergySeries& e) {
            return std::vector<double>(e.step.begin(), e.step.end());
        };
        c.series.push_back(
            {"E#dk#u run a", steps(ea), ea.e_kin, {}, SeriesStyle::Line, SeriesColour::Blue});
        c.series.push_back({"E#dk#u run b (perturbed)",
                            steps(eb),
                            eb.e_kin,
                            {},
                            SeriesStyle::Dashed,
                            SeriesColour::Red});
        c.series.push_back(
            {"E#dr#u run a", steps(ea), ea.e_rot, {}, SeriesStyle::Line, SeriesColour::Grey});
        c.series.push_back(
            {"E#dr#u run b", steps(eb), eb.e_rot, {}, SeriesStyle::Dashed, SeriesColour::Green});
        render::render_chart(c, dir / run_files::kFigures / ("twin_energies" + ext));
    }
    if (const DensityCorrelation* dc = tj.density_correlation.get(); dc && !dc->time_s.empty()) {
        Chart c;
        c.title = "Twin runs: correlation of the two density fields";
        c.x_label = "t (s)";
        c.y_label = "Pearson r of phi#da#u(x), phi#db#u(x)";
        c.series.push_back(
            {"r(t)", dc->time_s, dc->correlation, {}, SeriesStyle::Line, SeriesColour::Blue});
        render::render_chart(c, dir / run_files::kFigures / ("twin_density_correlation" + ext));
    }
}

}  // namespace granpipe
