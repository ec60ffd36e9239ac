#include "run/sweep_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include "analysis/ensemble.hpp"
#include "render/analysis_plots.hpp"
#include "render/regime_map.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;
namespace ga = granpipe::analysis;

namespace {

/// The order of the regimes in the legend (and their colours).
const std::vector<std::string>& regime_order() {
    static const std::vector<std::string> order{"free_fall", "density_waves", "uniform_flow",
                                                "jammed", "blew_up"};
    return order;
}

std::optional<double> number(const std::string& text) {
    double v = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return v;
}

std::vector<const SweepRow*> rows_of(const std::vector<SweepRow>& rows, std::size_t point) {
    std::vector<const SweepRow*> mine;
    for (const SweepRow& r : rows)
        if (r.point == point) mine.push_back(&r);
    return mine;
}

/// A point's regime: the most common among its seeds (ties: the first in regime_order),
/// with the smallest margin of its seeds, 0 when the seeds disagree.
std::pair<std::size_t, double> point_regime(const std::vector<const SweepRow*>& mine) {
    std::map<std::size_t, std::size_t> count;
    double margin = std::numeric_limits<double>::quiet_NaN();
    for (const SweepRow* r : mine) {
        const auto& order = regime_order();
        const auto at = std::find(order.begin(), order.end(), r->regime);
        ++count[static_cast<std::size_t>(at - order.begin())];
        if (r->margin && !(*r->margin >= margin)) margin = *r->margin;
    }
    std::size_t best = 0, most = 0;
    for (const auto& [regime, n] : count)
        if (n > most) {
            best = regime;
            most = n;
        }
    if (count.size() > 1) margin = 0.0;
    return {best, margin};
}

/// The mean and standard error over a point's seeds of one measure; nullopt without any.
std::optional<std::pair<double, double>> point_mean(const std::vector<const SweepRow*>& mine,
                                                    std::optional<double> SweepMeasures::*field) {
    std::vector<double> x;
    for (const SweepRow* r : mine)
        if (const auto& v = r->measures.*field) x.push_back(*v);
    if (x.empty()) return std::nullopt;
    if (x.size() == 1) return std::pair{x[0], 0.0};
    const ga::EnsembleSummary s = ga::ensemble_summary(x);
    return std::pair{s.mean, s.standard_error};
}

fs::path regime_map(const SweepPlan& plan, const std::vector<SweepRow>& rows, const fs::path& dir) {
    render::RegimeMap m;
    m.regimes = regime_order();
    const std::size_t axes = plan.keys.size();
    m.x_label = plan.keys[0];
    m.y_label = axes >= 2 ? plan.keys[1] : "";
    for (std::size_t p = 0; p < plan.point_values.size(); ++p) {
        const std::vector<std::string>& v = plan.point_values[p];
        if (std::find(m.columns.begin(), m.columns.end(), v[0]) == m.columns.end())
            m.columns.push_back(v[0]);
        const std::string row = axes >= 2 ? v[1] : "";
        if (std::find(m.rows.begin(), m.rows.end(), row) == m.rows.end()) m.rows.push_back(row);
    }
    for (std::size_t p = 0; p < plan.point_values.size(); ++p) {
        const std::vector<std::string>& v = plan.point_values[p];
        if (axes > 2 && !std::equal(v.begin() + 2, v.end(), plan.point_values[0].begin() + 2))
            continue;  // the map is of the first two axes, at the others' first values
        const auto [regime, margin] = point_regime(rows_of(rows, p));
        render::RegimeMapCell c;
        c.column = static_cast<std::size_t>(std::find(m.columns.begin(), m.columns.end(), v[0]) -
                                            m.columns.begin());
        const std::string row = axes >= 2 ? v[1] : "";
        c.row =
            static_cast<std::size_t>(std::find(m.rows.begin(), m.rows.end(), row) - m.rows.begin());
        c.regime = regime;
        c.margin = margin;
        m.cells.push_back(c);
    }
    m.title = "Flow regimes (most common over the seeds; number: smallest margin)";
    const fs::path file = dir / "regime_map.png";
    render::render_regime_map(m, file);
    return file;
}

fs::path fundamental_diagram(const SweepPlan& plan, const std::vector<SweepRow>& rows,
                             const fs::path& dir) {
    const auto width = std::find(plan.keys.begin(), plan.keys.end(), std::string("pipe.width_m"));
    std::map<std::string, render::ChartSeries> curves;
    for (std::size_t p = 0; p < plan.point_values.size(); ++p) {
        const auto mine = rows_of(rows, p);
        const auto phi = point_mean(mine, &SweepMeasures::mean_area_fraction);
        const auto flux = point_mean(mine, &SweepMeasures::mass_flux_kg_s);
        if (!phi || !flux) continue;
        const std::string label =
            width == plan.keys.end()
                ? std::string("all points")
                : "D = " +
                      plan.point_values[p][static_cast<std::size_t>(width - plan.keys.begin())] +
                      " m";
        render::ChartSeries& s = curves[label];
        s.label = label;
        s.style = render::SeriesStyle::PointsWithErrors;
        s.x.push_back(phi->first);
        s.y.push_back(flux->first);
        s.y_error.push_back(flux->second);
    }
    render::Chart c;
    c.title = "Fundamental diagram (mean ± SE over seeds)";
    c.x_label = "mean area fraction #gf";
    c.y_label = "mass flux M v#dcom#u / L (kg/s)";
    const render::SeriesColour colours[] = {
        render::SeriesColour::Blue, render::SeriesColour::Red, render::SeriesColour::Green,
        render::SeriesColour::Black, render::SeriesColour::Grey};
    std::size_t k = 0;
    for (auto& [label, s] : curves) {
        s.colour = colours[k++ % 5];
        c.series.push_back(s);
    }
    if (c.series.empty()) return {};
    const fs::path file = dir / "fundamental_diagram.png";
    render::render_chart(c, file);
    return file;
}

std::vector<fs::path> against_first_key(const SweepPlan& plan, const std::vector<SweepRow>& rows,
                                        const fs::path& dir) {
    std::vector<fs::path> files;
    for (const auto& v : plan.point_values)
        if (!number(v[0])) return files;  // not numbers: no axis to plot them on
    const struct {
        const char* name;
        std::optional<double> SweepMeasures::*field;
        const char* label;
    } measures[] = {
        {"mass_flux_kg_s", &SweepMeasures::mass_flux_kg_s, "mass flux (kg/s)"},
        {"mean_speed_m_s", &SweepMeasures::mean_speed_m_s, "mean speed v#dcom#u (m/s)"},
        {"density_fluctuation", &SweepMeasures::density_fluctuation,
         "density fluctuation std(#gf) / mean(#gf)"},
        {"plugs_per_sample", &SweepMeasures::plugs_per_sample, "plugs per density sample"},
    };
    for (const auto& m : measures) {
        render::ChartSeries s;
        s.style = render::SeriesStyle::PointsWithErrors;
        s.label = plan.keys.size() > 1 ? "every point of the other keys" : "";
        for (std::size_t p = 0; p < plan.point_values.size(); ++p) {
            const auto mean = point_mean(rows_of(rows, p), m.field);
            if (!mean) continue;
            s.x.push_back(*number(plan.point_values[p][0]));
            s.y.push_back(mean->first);
            s.y_error.push_back(mean->second);
        }
        if (s.x.empty()) continue;
        render::Chart c;
        c.title = fmt::format("{} against {} (mean ± SE over seeds)", m.name, plan.keys[0]);
        c.x_label = plan.keys[0];
        c.y_label = m.label;
        c.series.push_back(s);
        const fs::path file = dir / fmt::format("{}_vs_{}.png", m.name, plan.keys[0]);
        render::render_chart(c, file);
        files.push_back(file);
    }
    return files;
}

}  // namespace

std::vector<fs::path> draw_sweep_figures(const SweepPlan& plan, const std::vector<SweepRow>& rows) {
    const fs::path dir = plan.directory / run_files::kFigures;
    fs::create_directories(dir);
    std::vector<fs::path> files;
    if (!plan.keys.empty()) files.push_back(regime_map(plan, rows, dir));
    if (const fs::path f = fundamental_diagram(plan, rows, dir); !f.empty()) files.push_back(f);
    if (!plan.keys.empty())
        for (const fs::path& f : against_first_key(plan, rows, dir)) files.push_back(f);
    return files;
}

}  // namespace granpipe
