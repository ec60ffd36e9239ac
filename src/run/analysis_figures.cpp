#include "run/analysis_figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "render/analysis_plots.hpp"
#include "render/spectrum_slope_plot.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;
using nlohmann::json;
using render::Chart;
using render::ChartSeries;
using render::SeriesColour;
using render::SeriesStyle;

namespace {

bool available(const json& j, const char* key) {
    return j.contains(key) && j[key].is_object() && j[key].value("available", false);
}

std::vector<double> numbers(const json& j, const char* key) {
    std::vector<double> v;
    if (!j.contains(key) || !j[key].is_array()) return v;
    for (const auto& x : j[key]) v.push_back(x.is_number() ? x.get<double>() : std::nan(""));
    return v;
}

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

Chart velocity_profile_chart(const json& v, const json& run) {
    const double radius_m = run.value("grain_radius_m", 0.0);
    const double width_m = run.value("pipe_width_m", 0.0);
    const double free_m = run.value("free_width_m", 0.0);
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
    const auto y = numbers(v, "y_centre_m");
    std::vector<double> yr;
    for (double q : y) yr.push_back((q - y_lo) / radius_m);
    c.series.push_back({"bin means ± SE", yr, numbers(v, "v_mean_m_s"), numbers(v, "v_error_m_s"),
                        SeriesStyle::PointsWithErrors, SeriesColour::Blue});
    const double a = v.value("a", 0.0), b = v.value("b", 0.0), cc = v.value("c", 0.0);
    std::vector<double> xs, ps, ks;
    for (int i = 0; i <= 100; ++i) {
        const double s = -1.0 + 2.0 * i / 100.0;
        xs.push_back((y_mid + 0.5 * free_m * s - y_lo) / radius_m);
        ps.push_back(a + b * s + cc * s * s);
        ks.push_back(v.value("constant_m_s", 0.0));
    }
    c.series.push_back({"fitted parabola a + b s + c s#u2#d (s = ±1 at the inner surfaces)",
                        xs,
                        ps,
                        {},
                        SeriesStyle::Line,
                        SeriesColour::Red});
    c.series.push_back(
        {"fitted constant (plug flow)", xs, ks, {}, SeriesStyle::Dashed, SeriesColour::Black});
    c.notes.push_back(fmt::format("|c|/|a| = {:.3g}, flatness = {:.3g}: {}",
                                  v.value("relative_curvature", 0.0), v.value("flatness", 0.0),
                                  v.value("flat", false) ? "flat" : "not flat"));
    return c;
}

Chart spatial_spectrum_chart(const json& s) {
    Chart c;
    c.title = "Spatial power spectrum of the density (plug regime)";
    // wavenumber_per_m is m / L: cycles per metre, 1/lambda (not 2 pi / lambda).
    c.x_label = "wavenumber 1/#gl (cycles per m)";
    c.y_label = "power of #gf (m)";
    c.log_x = c.log_y = true;
    auto q = numbers(s, "wavenumber_per_m");
    auto p = numbers(s, "power");
    if (q.size() < 2) throw std::invalid_argument("spatial spectrum: fewer than 2 modes");
    q.erase(q.begin());
    p.erase(p.begin());
    c.series.push_back({"averaged periodogram", q, p, {}, SeriesStyle::Line, SeriesColour::Blue});
    const double L = s.value("pipe_length_m", 1.0);
    c.markers.push_back({static_cast<double>(s.value("peak_mode", 1)) / L, "largest peak"});
    c.notes.push_back(fmt::format(
        "peak wavelength {:.3g} m, prominence {:.3g}, p_global {:.3g}: {}",
        s.value("peak_wavelength_m", 0.0), s.value("prominence", 0.0), s.value("p_global", 1.0),
        s.value("dominant", false) ? "dominant" : "not dominant"));
    return c;
}

std::string bootstrap_p_text(const json& goodness_of_fit) {
    const double p = goodness_of_fit.value("p_value", 0.0);
    const int b = goodness_of_fit.value("n_bootstrap", 0);
    // No replicate reached the observed distance: p is below the resolution 1/B.
    if (p <= 0.0 && b > 0) return fmt::format("p < 1/B = {:.2g} (B = {})", 1.0 / b, b);
    return fmt::format("p = {:.3g}", p);
}

Chart distance_chart(const json& d, const std::string& title) {
    if (!d.contains("log_histogram"))
        throw std::invalid_argument("plug distances: no log_histogram");
    const json& h = d["log_histogram"];
    Chart c;
    c.title = title;
    c.x_label = "distance between neighbouring plugs (m)";
    c.y_label = "probability density (1/m)";
    c.log_x = c.log_y = true;
    c.series.push_back({"log-binned histogram",
                        numbers(h, "centres"),
                        numbers(h, "density"),
                        {},
                        SeriesStyle::Points,
                        SeriesColour::Black});
    if (d.contains("fit") && d["fit"].value("available", false)) {
        const json& f = d["fit"];
        const json& pl = f["power_law"];
        const double xmin = pl.value("xmin", 0.0), alpha = pl.value("alpha", 0.0);
        const double frac =
            pl.value("n_total", 0) > 0
                ? pl.value("n_tail", 0) / static_cast<double>(pl.value("n_total", 1))
                : 1.0;
        const auto edges = numbers(h, "edges");
        const double xmax = edges.empty() ? xmin * 10 : edges.back();
        if (xmin > 0 && xmax > xmin) {
            const auto x = geometric(xmin, xmax, 80);
            c.series.push_back(model(
                fmt::format("power law α = {:.2f}", alpha), x, SeriesStyle::Line, SeriesColour::Red,
                [&](double v) { return frac * (alpha - 1) / xmin * std::pow(v / xmin, -alpha); }));
            const json& t = f["truncated_power_law"];
            const double ta = t.value("alpha", 0.0), txmax = t.value("xmax", xmax);
            const double z = std::fabs(1.0 - ta) < 1e-9
                                 ? std::log(txmax / xmin)
                                 : (std::pow(txmax, 1 - ta) - std::pow(xmin, 1 - ta)) / (1 - ta);
            c.series.push_back(model(fmt::format("truncated power law α = {:.2f}", ta), x,
                                     SeriesStyle::Dashed, SeriesColour::Red,
                                     [&](double v) { return frac * std::pow(v, -ta) / z; }));
            const double lam = f["exponential"].value("rate", 0.0);
            c.series.push_back(
                model("exponential", x, SeriesStyle::Dashed, SeriesColour::Blue,
                      [&](double v) { return frac * lam * std::exp(-lam * (v - xmin)); }));
            const double mu = f["lognormal"].value("mu", 0.0),
                         sg = f["lognormal"].value("sigma", 1.0);
            const double surv = 0.5 * std::erfc((std::log(xmin) - mu) / (sg * std::numbers::sqrt2));
            c.series.push_back(
                model("log-normal", x, SeriesStyle::Dotted, SeriesColour::Green, [&](double v) {
                    const double u = (std::log(v) - mu) / sg;
                    return frac * std::exp(-0.5 * u * u) /
                           (v * sg * std::sqrt(2 * std::numbers::pi) * surv);
                }));
            c.markers.push_back({xmin, "x#dmin#u"});
            c.notes.push_back(fmt::format("n = {}, tail {}; bootstrap {}; verdict: {}",
                                          d.value("n", 0), pl.value("n_tail", 0),
                                          bootstrap_p_text(f["goodness_of_fit"]),
                                          readable(f.value("verdict", std::string()))));
            c.notes.push_back(
                fmt::format("LR vs exponential: {}, vs log-normal: {}",
                            readable(f["vs_exponential"].value("favoured", std::string())),
                            readable(f["vs_lognormal"].value("favoured", std::string()))));
        }
    } else if (d.contains("fit")) {
        c.notes.push_back("no fit: " + d["fit"].value("reason", std::string()).substr(0, 80));
    }
    return c;
}

void draw_distance_figure(const json& d, const std::string& title, const fs::path& path) {
    if (!d.contains("log_histogram")) return;
    render::render_chart(distance_chart(d, title), path);
}

void draw_time_spectrum_figure(const json& psd, const json& slope, const std::string& title,
                               const fs::path& path) {
    Chart c;
    c.title = title;
    c.x_label = "frequency f (Hz)";
    c.y_label = "PSD of the grain count (1/Hz)";
    c.log_x = c.log_y = true;
    const auto f = numbers(psd, "frequency_hz");
    const auto p = numbers(psd, "power");
    c.series.push_back({"Welch periodogram", f, p, {}, SeriesStyle::Line, SeriesColour::Blue});
    const double lo = slope.value("f_lo_hz", 0.0), hi = slope.value("f_hi_hz", 0.0);
    if (lo > 0 && hi > lo && slope.contains("fit")) {
        const double a = slope["fit"].value("intercept", 0.0), b = slope["fit"].value("slope", 0.0);
        const auto x = geometric(lo, hi, 40);
        c.series.push_back(model(fmt::format("fit α = {:.2f} ± {:.2f}", slope.value("alpha", 0.0),
                                             slope.value("alpha_error", 0.0)),
                                 x, SeriesStyle::Line, SeriesColour::Red,
                                 [&](double v) { return std::pow(10.0, a + b * std::log10(v)); }));
        const double xm = std::sqrt(lo * hi), ym = std::pow(10.0, a + b * std::log10(xm));
        c.series.push_back(model("f#u-4/3#d law", x, SeriesStyle::Dashed, SeriesColour::Black,
                                 [&](double v) { return ym * std::pow(v / xm, -4.0 / 3.0); }));
        c.markers.push_back({lo, "f#dlo#u"});
        c.markers.push_back({hi, "f#dhi#u"});
    }
    render::render_chart(c, path);
}

std::vector<fs::path> make_analysis_figures(const fs::path& out, const json& a,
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
        } catch (const json::exception&) {
        }
    };
    if (available(a, "distances")) {
        attempt("plug_distances", [&](const fs::path& p) {
            draw_distance_figure(a["distances"], "Distances between neighbouring plugs", p);
        });
    }
    if (available(a, "time_spectrum")) {
        attempt("time_spectrum", [&](const fs::path& p) {
            draw_time_spectrum_figure(a["time_spectrum"]["psd"], a["time_spectrum"]["slope"],
                                      "Grains in a fixed window: spectrum in time", p);
        });
    }
    if (available(a, "time_spectrum") && a["time_spectrum"].contains("local_slope")) {
        attempt("time_spectrum_slope", [&](const fs::path& p) {
            const json& t = a["time_spectrum"];
            render::SpectrumSlopeFigure fig;
            fig.frequency_hz = numbers(t["local_slope"], "frequency_hz");
            fig.alpha = numbers(t["local_slope"], "alpha");
            fig.grain_passage_hz = t.value("grain_passage_hz", 0.0);
            fig.f_top_hz = t.value("f_top_hz", 0.0);
            const json& s = t["slope"];
            if (s.value("available", false)) {
                fig.fit_alpha = s.value("alpha", 0.0);
                fig.fit_alpha_error = s.value("alpha_error", 0.0);
                fig.fit_f_lo_hz = s.value("f_lo_hz", 0.0);
                fig.fit_f_hi_hz = s.value("f_hi_hz", 0.0);
            } else {
                fig.note = "no fit: " + s.value("reason", std::string()).substr(0, 80);
            }
            render::render_spectrum_slope(fig, p);
        });
    }
    if (available(a, "spatial_spectrum"))
        attempt("spatial_spectrum", [&](const fs::path& p) {
            render::render_chart(spatial_spectrum_chart(a["spatial_spectrum"]), p);
        });
    if (available(a, "velocity_profile") && a.contains("run")) {
        attempt("velocity_profile", [&](const fs::path& p) {
            render::render_chart(velocity_profile_chart(a["velocity_profile"], a["run"]), p);
        });
    }
    return written;
}

}  // namespace granpipe
