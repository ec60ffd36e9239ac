#include "run/analysis_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "render/analysis_plots.hpp"
#include "render/spectrum_slope_plot.hpp"

namespace granpipe {

namespace fs = std::filesystem;
namespace ga = granpipe::analysis;
using render::Chart;
using render::ChartSeries;
using render::SeriesColour;
using render::SeriesStyle;

namespace {

std::vector<double> geometric(double lo, double hi, int n) {
    std::vector<double> x;
    for (int i = 0; i < n; ++i) x.push_back(lo * std::pow(hi / lo, i / (n - 1.0)));
    return x;
}

ChartSeries model(const std::string& label, const std::vector<double>& x, SeriesStyle style,
                  SeriesColour colour, auto&& pdf) {
    ChartSeries s{label, x, {}, {}, style, colour};
    for (double v : x) s.y.push_back(pdf(v));
    return s;
}

/// A key of analysis.json in words: "power_law" -> "power law", as the legend says.
std::string readable(std::string key) {
    if (key == "lognormal") return "log-normal";
    std::replace(key.begin(), key.end(), '_', ' ');
    return key;
}

}  // namespace

Chart velocity_profile_chart(const ga::VelocityProfile& v, const AnalysedRun& run) {
    const double radius_m = run.grain_radius_m;
    const double width_m = run.pipe_width_m;
    const double free_m = run.free_width_m;
    if (!(radius_m > 0.0) || !(free_m > 0.0) || !(width_m >= free_m))
        throw std::invalid_argument("velocity profile: analysis.json lacks the pipe's widths");
    // The fit (analysis/velocity_profile.hpp) spans the free width [y_lo, y_hi] between the
    // walls' inner surfaces, the tops of the wall grains: s = (y - y_mid) / (free / 2).
    const double y_lo = 0.5 * (width_m - free_m);
    const double y_mid = 0.5 * width_m;
    Chart c;
    c.title = "Axial velocity across the pipe (plug regime)";
    c.x_label = "distance from the lower wall's inner surface (tops of its grains) / R";
    c.y_label = "v#dx#u (m/s)";
    std::vector<double> yr;
    for (double q : v.y_centre_m) yr.push_back((q - y_lo) / radius_m);
    c.series.push_back({"bin means ± SE", yr, v.v_mean_m_s, v.v_error_m_s,
                        SeriesStyle::PointsWithErrors, SeriesColour::Blue});
    std::vector<double> xs, ps, ks;
    for (int i = 0; i <= 100; ++i) {
        const double s = -1.0 + 2.0 * i / 100.0;
        xs.push_back((y_mid + 0.5 * free_m * s - y_lo) / radius_m);
        ps.push_back(v.a + v.b * s + v.c * s * s);
        ks.push_back(v.constant_m_s);
    }
    c.series.push_back({"fitted parabola a + b s + c s#u2#d (s = ±1 at the inner surfaces)",
                        xs,
                        ps,
                        {},
                        SeriesStyle::Line,
                        SeriesColour::Red});
    c.series.push_back(
        {"fitted constant (plug flow)", xs, ks, {}, SeriesStyle::Dashed, SeriesColour::Black});
    c.notes.push_back(fmt::format("|c|/|a| = {:.3g}, flatness = {:.3g}: {}", v.relative_curvature,
                                  v.flatness, v.flat ? "flat" : "not flat"));
    return c;
}

Chart spatial_spectrum_chart(const ga::SpatialSpectrum& s) {
    Chart c;
    c.title = "Spatial power spectrum of the density (plug regime)";
    // wavenumber_per_m is m / L: cycles per metre, 1/lambda (not 2 pi / lambda).
    c.x_label = "wavenumber 1/#gl (cycles per m)";
    c.y_label = "power of #gf (m)";
    c.log_x = c.log_y = true;
    if (s.wavenumber_per_m.size() < 2 || s.power.size() != s.wavenumber_per_m.size())
        throw std::invalid_argument("spatial spectrum: fewer than 2 modes");
    // Mode 0, the mean, has no place on a log axis.
    const std::vector<double> q(s.wavenumber_per_m.begin() + 1, s.wavenumber_per_m.end());
    const std::vector<double> p(s.power.begin() + 1, s.power.end());
    c.series.push_back({"averaged periodogram", q, p, {}, SeriesStyle::Line, SeriesColour::Blue});
    c.markers.push_back({static_cast<double>(s.peak_mode) / s.pipe_length_m, "largest peak"});
    c.notes.push_back(fmt::format(
        "peak wavelength {:.3g} m, prominence {:.3g}, p_global {:.3g}: {}", s.peak_wavelength_m,
        s.prominence, s.p_global, s.dominant ? "dominant" : "not dominant"));
    return c;
}

std::string bootstrap_p_text(const ga::PowerLawGof& goodness_of_fit) {
    const double p = goodness_of_fit.p_value;
    const std::size_t b = goodness_of_fit.n_bootstrap;
    // No replicate reached the observed distance: p is below the resolution 1/B.
    if (p <= 0.0 && b > 0)
        return fmt::format("p < 1/B = {:.2g} (B = {})", 1.0 / static_cast<double>(b), b);
    return fmt::format("p = {:.3g}", p);
}

namespace {

/// The CSN fits of `f` over [xmin, xmax], each normalised to the tail's share of the data.
void add_fitted_models(Chart& c, const ga::PowerLawAnalysis& f, double xmax) {
    const ga::PowerLawFit& pl = f.power_law;
    const double xmin = pl.xmin, alpha = pl.alpha;
    const double frac =
        pl.n_total > 0 ? static_cast<double>(pl.n_tail) / static_cast<double>(pl.n_total) : 1.0;
    const auto x = geometric(xmin, xmax, 80);
    c.series.push_back(
        model(fmt::format("power law α = {:.2f}", alpha), x, SeriesStyle::Line, SeriesColour::Red,
              [&](double v) { return frac * (alpha - 1) / xmin * std::pow(v / xmin, -alpha); }));
    const double ta = f.truncated_power_law.alpha, txmax = f.truncated_power_law.xmax;
    const double z = std::fabs(1.0 - ta) < 1e-9
                         ? std::log(txmax / xmin)
                         : (std::pow(txmax, 1 - ta) - std::pow(xmin, 1 - ta)) / (1 - ta);
    c.series.push_back(model(fmt::format("truncated power law α = {:.2f}", ta), x,
                             SeriesStyle::Dashed, SeriesColour::Red,
                             [&](double v) { return frac * std::pow(v, -ta) / z; }));
    const double lam = f.exponential.rate;
    c.series.push_back(model("exponential", x, SeriesStyle::Dashed, SeriesColour::Blue,
                             [&](double v) { return frac * lam * std::exp(-lam * (v - xmin)); }));
    const double mu = f.lognormal.mu, sg = f.lognormal.sigma;
    const double surv = 0.5 * std::erfc((std::log(xmin) - mu) / (sg * std::numbers::sqrt2));
    c.series.push_back(
        model("log-normal", x, SeriesStyle::Dotted, SeriesColour::Green, [&](double v) {
            const double u = (std::log(v) - mu) / sg;
            return frac * std::exp(-0.5 * u * u) /
                   (v * sg * std::sqrt(2 * std::numbers::pi) * surv);
        }));
    c.markers.push_back({xmin, "x#dmin#u"});
}

}  // namespace

Chart distance_chart(const DistanceSet& d, const std::string& title) {
    if (!d.log_histogram) throw std::invalid_argument("plug distances: no log_histogram");
    const ga::LogHistogram& h = *d.log_histogram;
    Chart c;
    c.title = title;
    c.x_label = "distance between neighbouring plugs (m)";
    c.y_label = "probability density (1/m)";
    c.log_x = c.log_y = true;
    c.series.push_back({"log-binned histogram",
                        h.centres,
                        h.density,
                        {},
                        SeriesStyle::Points,
                        SeriesColour::Black});
    if (!d.fit.available()) {
        c.notes.push_back("no fit: " + d.fit.reason().substr(0, 80));
        return c;
    }
    const ga::PowerLawAnalysis& f = *d.fit;
    const double xmin = f.power_law.xmin;
    const double xmax = h.edges.empty() ? xmin * 10 : h.edges.back();
    if (xmin > 0 && xmax > xmin) {
        add_fitted_models(c, f, xmax);
        c.notes.push_back(fmt::format("n = {}, tail {}; bootstrap {}; verdict: {}", d.n,
                                      f.power_law.n_tail, bootstrap_p_text(f.goodness_of_fit),
                                      readable(f.verdict)));
        c.notes.push_back(fmt::format("LR vs exponential: {}, vs log-normal: {}",
                                      readable(f.vs_exponential.favoured),
                                      readable(f.vs_lognormal.favoured)));
    }
    return c;
}

void draw_distance_figure(const DistanceSet& d, const std::string& title, const fs::path& path) {
    if (!d.log_histogram) return;
    render::render_chart(distance_chart(d, title), path);
}

void draw_time_spectrum_figure(const std::vector<double>& frequency_hz,
                               const std::vector<double>& power, const ga::SpectralSlope* slope,
                               const std::string& title, const fs::path& path) {
    Chart c;
    c.title = title;
    c.x_label = "frequency f (Hz)";
    c.y_label = "PSD of the grain count (1/Hz)";
    c.log_x = c.log_y = true;
    c.series.push_back(
        {"Welch periodogram", frequency_hz, power, {}, SeriesStyle::Line, SeriesColour::Blue});
    const double lo = slope ? slope->f_lo_hz : 0.0, hi = slope ? slope->f_hi_hz : 0.0;
    if (lo > 0 && hi > lo) {
        const double a = slope->fit.intercept, b = slope->fit.slope;
        const auto x = geometric(lo, hi, 40);
        c.series.push_back(
            model(fmt::format("fit α = {:.2f} ± {:.2f}", slope->alpha, slope->alpha_error), x,
                  SeriesStyle::Line, SeriesColour::Red,
                  [&](double v) { return std::pow(10.0, a + b * std::log10(v)); }));
        const double xm = std::sqrt(lo * hi), ym = std::pow(10.0, a + b * std::log10(xm));
        c.series.push_back(model("f#u-4/3#d law", x, SeriesStyle::Dashed, SeriesColour::Black,
                                 [&](double v) { return ym * std::pow(v / xm, -4.0 / 3.0); }));
        c.markers.push_back({lo, "f#dlo#u"});
        c.markers.push_back({hi, "f#dhi#u"});
    }
    render::render_chart(c, path);
}

std::vector<fs::path> make_analysis_figures(const fs::path& out, const AnalysisReport& a,
                                            const std::string& format) {
    std::vector<fs::path> written;
    auto attempt = [&](const std::string& stem, auto&& draw) {
        const fs::path p = out / (stem + "." + format);
        try {
            draw(p);
            if (fs::exists(p)) written.push_back(p);
        } catch (const std::invalid_argument&) {
            // A figure the data cannot make is skipped; analysis.json says why. A file
            // that cannot be written is an error of the whole set.
        }
    };
    if (a.distances.available()) {
        attempt("plug_distances", [&](const fs::path& p) {
            draw_distance_figure(*a.distances, "Distances between neighbouring plugs", p);
        });
    }
    if (const TimeSpectrumSection* t = a.time_spectrum.get()) {
        attempt("time_spectrum", [&](const fs::path& p) {
            draw_time_spectrum_figure(t->psd.frequency_hz, t->psd.power, t->slope.get(),
                                      "Grains in a fixed window: spectrum in time", p);
        });
        attempt("time_spectrum_slope", [&](const fs::path& p) {
            render::SpectrumSlopeFigure fig;
            fig.frequency_hz = t->local_slope.frequency_hz;
            fig.alpha = t->local_slope.alpha;
            fig.grain_passage_hz = t->grain_passage_hz;
            fig.f_top_hz = t->f_top_hz;
            if (const SlopeFit* s = t->slope.get()) {
                fig.fit_alpha = s->alpha;
                fig.fit_alpha_error = s->alpha_error;
                fig.fit_f_lo_hz = s->f_lo_hz;
                fig.fit_f_hi_hz = s->f_hi_hz;
            } else {
                fig.note = "no fit: " + t->slope.reason().substr(0, 80);
            }
            render::render_spectrum_slope(fig, p);
        });
    }
    if (a.spatial_spectrum.available())
        attempt("spatial_spectrum", [&](const fs::path& p) {
            render::render_chart(spatial_spectrum_chart(*a.spatial_spectrum), p);
        });
    if (a.velocity_profile.available()) {
        attempt("velocity_profile", [&](const fs::path& p) {
            render::render_chart(velocity_profile_chart(*a.velocity_profile, a.run), p);
        });
    }
    return written;
}

}  // namespace granpipe
