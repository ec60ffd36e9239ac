#include "run/report_claims.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace granpipe {

namespace {

/// The decimal exponent of |x| > 0.
int decade_of(double x) {
    return static_cast<int>(std::floor(std::log10(std::fabs(x))));
}

std::string fixed(double x, int decimals) {
    return fmt::format("{:.{}f}", x, decimals);
}

/// A row of a claim without a number.
ClaimRow stated(std::string claim, std::string statement) {
    ClaimRow row;
    row.claim = std::move(claim);
    row.statement = std::move(statement);
    return row;
}

ClaimRow measured(std::string claim, std::string statement, std::string quantity, double value,
                  std::string value_key) {
    ClaimRow row;
    row.claim = std::move(claim);
    row.statement = std::move(statement);
    row.quantity = std::move(quantity);
    row.value = value;
    row.value_key = std::move(value_key);
    row.verdict = "measured";
    return row;
}

ClaimRow with_error(ClaimRow row, std::optional<double> error, std::string key) {
    if (error) {
        row.uncertainty = *error;
        row.uncertainty_key = std::move(key);
    }
    return row;
}

ClaimRow counted(ClaimRow row) {
    row.integral = true;
    return row;
}

ClaimRow judged(ClaimRow row, std::string verdict, std::string key, VerdictTone tone) {
    row.verdict = std::move(verdict);
    row.verdict_key = std::move(key);
    row.tone = tone;
    return row;
}

ClaimRow noted(ClaimRow row, std::string note) {
    row.note = std::move(note);
    return row;
}

/// The row of a section that has no data: its key "available" is false.
ClaimRow missing(std::string claim, std::string statement, const std::string& section,
                 const std::string& reason) {
    ClaimRow row = stated(std::move(claim), std::move(statement));
    row.verdict = "not available";
    row.verdict_key = section + "/available";
    row.tone = VerdictTone::Unavailable;
    row.note = reason;
    return row;
}

/// The rows `add` makes of a section, or the row that says why the section has none.
template <typename Part, typename Add>
void add_section(std::vector<ClaimRow>& rows, const char* claim, const char* statement,
                 const char* key, const Section<Part>& section, Add add) {
    if (const Part* part = section.get()) {
        add(rows, *part);
    } else {
        rows.push_back(missing(claim, statement, key, section.reason()));
    }
}

/// The CSN verdict (analysis::PowerLawAnalysis::verdict) against "distances look
/// power-law distributed".
VerdictTone power_law_tone(const std::string& verdict) {
    if (verdict == "power_law_favoured" || verdict == "plausible_but_not_unique")
        return VerdictTone::Supported;
    if (verdict == "insufficient_range") return VerdictTone::Inconclusive;
    return VerdictTone::NotSupported;
}

std::string words(std::string text) {
    std::replace(text.begin(), text.end(), '_', ' ');
    return text;
}

/// The power-law fit of a set of distances at `key` (the set's "fit").
void add_power_law(std::vector<ClaimRow>& rows, const std::string& claim,
                   const std::string& statement, const Section<analysis::PowerLawAnalysis>& fit,
                   const std::string& key) {
    if (const analysis::PowerLawAnalysis* f = fit.get()) {
        rows.push_back(
            noted(judged(with_error(measured(claim, statement, "power-law exponent alpha",
                                             f->power_law.alpha, key + "/power_law/alpha"),
                                    f->power_law.alpha_error, key + "/power_law/alpha_error"),
                         words(f->verdict), key + "/verdict", power_law_tone(f->verdict)),
                  fmt::format("tail of {} of {} distances from x_min = {:.3g} m, {:.2g} decades",
                              f->power_law.n_tail, f->power_law.n_total, f->power_law.xmin,
                              f->tail_decades)));
        rows.push_back(
            with_error(measured(claim, "the power law against synthetic data (CSN bootstrap)",
                                "goodness-of-fit p", f->goodness_of_fit.p_value,
                                key + "/goodness_of_fit/p_value"),
                       f->goodness_of_fit.p_value_error, key + "/goodness_of_fit/p_value_error"));
    } else {
        rows.push_back(missing(claim, statement, key, fit.reason()));
    }
}

/// The fit of a spectrum in time at `key` (its "slope"), and its test against 4/3.
template <typename Slope>
void add_time_slope(std::vector<ClaimRow>& rows, const std::string& statement,
                    const Section<Slope>& slope,
                    const std::optional<analysis::FourThirdsTest>& four_thirds,
                    const std::string& key, const std::string& test_key) {
    const Slope* s = slope.get();
    if (s == nullptr) {
        rows.push_back(missing("-", statement, key, slope.reason()));
        return;
    }
    ClaimRow row = noted(
        with_error(measured("-", statement, "spectral exponent alpha", s->alpha, key + "/alpha"),
                   s->alpha_error, key + "/alpha_error"),
        fmt::format("fitted over {:.3g} to {:.3g} Hz ({:.2g} decades)", s->f_lo_hz, s->f_hi_hz,
                    s->decades));
    if (four_thirds && four_thirds->tested) {
        row = judged(
            std::move(row),
            four_thirds->consistent_2sigma ? "consistent with 4/3" : "differs from 4/3",
            test_key + "/consistent_2sigma",
            four_thirds->consistent_2sigma ? VerdictTone::Supported : VerdictTone::NotSupported);
    } else if (four_thirds) {
        row = noted(
            judged(std::move(row), "not tested", test_key + "/tested", VerdictTone::Inconclusive),
            four_thirds->reason);
    }
    rows.push_back(std::move(row));
}

void add_flow(std::vector<ClaimRow>& rows, const FlowSection& flow) {
    ClaimRow row = stated("-", "the grains keep flowing");
    if (!flow.resting_fraction.empty()) {
        const std::size_t last = flow.resting_fraction.size() - 1;
        row = measured("-", "the grains keep flowing", "fraction of grains at rest, last state",
                       flow.resting_fraction[last], fmt::format("/flow/resting_fraction/{}", last));
    }
    rows.push_back(noted(judged(std::move(row), flow.jammed ? "jammed" : "flowing", "/flow/jammed",
                                flow.jammed ? VerdictTone::NotSupported : VerdictTone::Supported),
                         flow.criterion));
}

constexpr const char* kFall = "grains first fall freely, then the flow turns unstable";

void add_transition(std::vector<ClaimRow>& rows, const TransitionSection& t) {
    const std::string fall = kFall;
    ClaimRow departure =
        t.departed
            ? counted(measured("1a", fall, "departure from free fall (step)",
                               static_cast<double>(t.departure_step), "/transition/departure_step"))
            : stated("1a", fall);
    rows.push_back(
        noted(judged(std::move(departure), t.departed ? "departs from free fall" : "no departure",
                     "/transition/departed",
                     t.departed ? VerdictTone::Supported : VerdictTone::NotSupported),
              t.criterion));
    rows.push_back(
        noted(counted(measured("1a", "the kinetic energy peaks", "peak of e_kin (step)",
                               static_cast<double>(t.peak_step), "/transition/peak_step")),
              fmt::format("e_kin at the peak: {:.3g} of free fall", t.peak_ratio_to_free_fall)));
    if (!t.has_plateau) {
        ClaimRow none = stated("1b", "afterwards E_k stays roughly constant");
        rows.push_back(judged(std::move(none), "no plateau", "/transition/has_plateau",
                              VerdictTone::Inconclusive));
        return;
    }
    const std::string plateau = "afterwards E_k stays roughly constant";
    rows.push_back(with_error(measured("1b", plateau, "plateau e_kin (J)", t.plateau_e_kin.mean,
                                       "/transition/plateau_e_kin/mean"),
                              t.plateau_e_kin.standard_error,
                              "/transition/plateau_e_kin/standard_error"));
    rows.push_back(measured("1b", "with small fluctuations", "std / mean of the plateau e_kin",
                            t.plateau_e_kin.relative_fluctuation,
                            "/transition/plateau_e_kin/relative_fluctuation"));
    rows.push_back(with_error(
        measured("1c", "E_r stays very small", "plateau e_rot / e_kin", t.plateau_rot_over_kin.mean,
                 "/transition/plateau_rot_over_kin/mean"),
        t.plateau_rot_over_kin.standard_error, "/transition/plateau_rot_over_kin/standard_error"));
}

void add_plugs(std::vector<ClaimRow>& rows, const PlugsSection& p) {
    rows.push_back(noted(
        with_error(measured("2a", "density waves: dense plugs", "plugs per sample",
                            p.count_per_sample.mean.value_or(NAN), "/plugs/count_per_sample/mean"),
                   p.count_per_sample.standard_error, "/plugs/count_per_sample/standard_error"),
        p.criterion.text));
    rows.push_back(counted(measured("2b", "plugs converge", "merges",
                                    static_cast<double>(p.events.merges), "/plugs/events/merges")));
    rows.push_back(counted(measured("2b", "and diverge", "splits",
                                    static_cast<double>(p.events.splits), "/plugs/events/splits")));
}

/// After the wavelength, in the paper's order; a run without plugs has its row of 2a.
void add_plug_velocities(std::vector<ClaimRow>& rows, const PlugsSection& p) {
    const auto& bands = p.velocity.pattern_m_s;
    rows.push_back(
        with_error(measured("2d", "plugs move with their own velocity", "dense bands' speed (m/s)",
                            bands.mean.value_or(NAN), "/plugs/velocity/pattern_m_s/mean"),
                   bands.standard_error, "/plugs/velocity/pattern_m_s/standard_error"));
    rows.push_back(with_error(measured("2d", "tracked plugs", "plug velocity (m/s)",
                                       p.velocity.plug_m_s, "/plugs/velocity/plug_m_s"),
                              p.velocity.plug_error_m_s, "/plugs/velocity/plug_error_m_s"));
    rows.push_back(measured("2d", "beside the grains", "centre-of-mass velocity (m/s)",
                            p.velocity.com_m_s, "/plugs/velocity/com_m_s"));
}

constexpr const char* kWavelength = "no definite wavelength";

void add_wavelength(std::vector<ClaimRow>& rows, const SpatialSection& s) {
    const std::string statement = kWavelength;
    rows.push_back(
        noted(judged(measured("2c", statement, "peak wavelength (m)", s.peak_wavelength_m,
                              "/spatial_spectrum/peak_wavelength_m"),
                     s.dominant ? "dominant wavelength" : "no dominant wavelength",
                     "/spatial_spectrum/dominant",
                     s.dominant ? VerdictTone::NotSupported : VerdictTone::Supported),
              fmt::format("mode {}, global p = {:.2g}{}", s.peak_mode, s.p_global,
                          s.peak_at_edge ? " (at the edge of the spectrum)" : "")));
}

constexpr const char* kFlat = "the axial velocity profile is flat";

void add_profile(std::vector<ClaimRow>& rows, const ProfileSection& v) {
    const std::string statement = kFlat;
    rows.push_back(
        noted(judged(with_error(measured("3", statement, "parabola's centre-to-wall drop c (m/s)",
                                         v.c, "/velocity_profile/c"),
                                v.c_error, "/velocity_profile/c_error"),
                     v.flat ? "flat" : "not flat", "/velocity_profile/flat",
                     v.flat ? VerdictTone::Supported : VerdictTone::NotSupported),
              fmt::format("|c| / |a| = {:.3g}: flat below 0.1, or c within 2 sigma of 0",
                          v.relative_curvature)));
    rows.push_back(measured("3", "in the interior", "flatness of the central bins", v.flatness,
                            "/velocity_profile/flatness"));
}

/// What an observable of ensemble.json measures, and the claim it belongs to.
struct ObservableLabel {
    const char* name;
    const char* claim;
    const char* statement;
    const char* quantity;
};

constexpr ObservableLabel kLabels[] = {
    {"departure_step", "1a", "grains first fall freely, then the flow turns unstable",
     "departure from free fall (step)"},
    {"peak_step", "1a", "the kinetic energy peaks", "peak of e_kin (step)"},
    {"peak_e_kin_J", "1a", "the kinetic energy peaks", "peak e_kin (J)"},
    {"plateau_e_kin_J", "1b", "afterwards E_k stays roughly constant", "plateau e_kin (J)"},
    {"plateau_e_kin_relative_fluctuation", "1b", "with small fluctuations",
     "std / mean of the plateau e_kin"},
    {"plateau_e_rot_J", "1c", "E_r stays very small", "plateau e_rot (J)"},
    {"plateau_rot_over_kin", "1c", "E_r stays very small", "plateau e_rot / e_kin"},
    {"plugs_per_sample", "2a", "density waves: dense plugs", "plugs per sample"},
    {"plug_length_m", "2a", "density waves: dense plugs", "plug length (m)"},
    {"merges", "2b", "plugs converge", "merges"},
    {"splits", "2b", "and diverge", "splits"},
    {"spatial_peak_p_global", "2c", "no definite wavelength", "global p of the spatial peak"},
    {"pattern_velocity_m_s", "2d", "plugs move with their own velocity",
     "dense bands' speed (m/s)"},
    {"plug_velocity_m_s", "2d", "tracked plugs", "plug velocity (m/s)"},
    {"com_velocity_m_s", "2d", "beside the grains", "centre-of-mass velocity (m/s)"},
    {"profile_relative_curvature", "3", "the axial velocity profile is flat",
     "relative curvature |c| / |a|"},
    {"mean_distance_m", "6", "distances between plugs", "mean distance between plugs (m)"},
    {"time_spectrum_alpha", "-", "(literature) the spectrum in time goes as f^-4/3",
     "spectral exponent alpha"},
};

/// A JSON pointer's reference token for `name` (RFC 6901: ~ and / escaped).
std::string pointer_token(const std::string& name) {
    std::string out;
    for (const char c : name) {
        if (c == '~')
            out += "~0";
        else if (c == '/')
            out += "~1";
        else
            out += c;
    }
    return out;
}

}  // namespace

NumberText format_number(double value, std::optional<double> uncertainty, bool integral) {
    NumberText t;
    if (!std::isfinite(value)) {
        t.value = std::isnan(value) ? "none" : (value > 0 ? "inf" : "-inf");
        return t;
    }
    const bool has_error = uncertainty && std::isfinite(*uncertainty) && *uncertainty > 0.0;
    if (integral && !has_error) {
        t.value = fixed(value, 0);
        return t;
    }
    const double magnitude = value != 0.0 ? std::fabs(value) : (has_error ? *uncertainty : 0.0);
    if (magnitude > 0.0 && (magnitude < 1e-2 || magnitude >= 1e5))
        t.exponent = decade_of(magnitude);
    const double scale = std::pow(10.0, -t.exponent);
    const double v = value * scale;
    if (!has_error) {
        const int decimals = v != 0.0 ? std::max(0, 3 - decade_of(v)) : 0;
        t.value = fixed(v, decimals);
        return t;
    }
    const double u = *uncertainty * scale;
    const int decade = decade_of(u);
    const int digits = u / std::pow(10.0, decade) < 3.0 ? 2 : 1;
    const int last_place = decade - digits + 1;  // the decimal place of the last digit shown
    if (last_place >= 0) {
        const double unit = std::pow(10.0, last_place);
        t.value = fixed(std::round(v / unit) * unit, 0);
        t.uncertainty = fixed(std::round(u / unit) * unit, 0);
    } else {
        t.value = fixed(v, -last_place);
        t.uncertainty = fixed(u, -last_place);
    }
    return t;
}

std::vector<ClaimRow> run_claims(const AnalysisReport& report) {
    std::vector<ClaimRow> rows;
    add_section(rows, "-", "the grains keep flowing", "/flow", report.flow, add_flow);
    add_section(rows, "1a", kFall, "/transition", report.transition, add_transition);
    add_section(rows, "2a", "density waves: dense plugs", "/plugs", report.plugs, add_plugs);
    add_section(rows, "2c", kWavelength, "/spatial_spectrum", report.spatial_spectrum,
                add_wavelength);
    if (const PlugsSection* p = report.plugs.get()) add_plug_velocities(rows, *p);
    add_section(rows, "3", kFlat, "/velocity_profile", report.velocity_profile, add_profile);
    const char* distances = "distances between plugs look power-law distributed";
    add_section(rows, "6", distances, "/distances", report.distances,
                [&](std::vector<ClaimRow>& out, const DistancesSection& d) {
                    add_power_law(out, "6", distances, d.fit, "/distances/fit");
                });
    const char* spectrum = "(literature) the spectrum in time goes as f^-4/3";
    add_section(rows, "-", spectrum, "/time_spectrum", report.time_spectrum,
                [&](std::vector<ClaimRow>& out, const TimeSpectrumSection& t) {
                    add_time_slope(out, spectrum, t.slope, t.vs_four_thirds, "/time_spectrum/slope",
                                   "/time_spectrum/vs_four_thirds");
                });
    return rows;
}

std::vector<ClaimRow> ensemble_claims(const EnsembleResult& ensemble) {
    std::vector<ClaimRow> rows;
    const auto& observables = ensemble.summary.observables;
    auto add_observable = [&](const std::string& name, const char* claim, const char* statement,
                              const char* quantity) {
        const auto it = observables.find(name);
        if (it == observables.end()) return;
        const std::string key = "/summary/" + pointer_token(name);
        if (it->second.n == 0) {
            ClaimRow none = stated(claim, statement);
            none.quantity = quantity;
            rows.push_back(
                judged(std::move(none), "no seed has it", key + "/n", VerdictTone::Unavailable));
            return;
        }
        rows.push_back(
            noted(with_error(measured(claim, statement, quantity, it->second.mean, key + "/mean"),
                             it->second.standard_error, key + "/standard_error"),
                  fmt::format("mean of {} of {} seeds", it->second.n, ensemble.n_seeds)));
    };
    for (const ObservableLabel& label : kLabels)
        add_observable(label.name, label.claim, label.statement, label.quantity);
    for (const auto& [name, summary] : observables) {
        const bool labelled = std::any_of(std::begin(kLabels), std::end(kLabels),
                                          [&](const ObservableLabel& l) { return name == l.name; });
        if (!labelled) add_observable(name, "-", "measured on each seed", name.c_str());
    }
    const DominantSeeds& dominant = ensemble.summary.dominant_wavelength_seeds;
    rows.push_back(
        noted(counted(measured("2c", "no definite wavelength", "seeds with a dominant wavelength",
                               static_cast<double>(dominant.dominant),
                               "/summary/dominant_wavelength_seeds/dominant")),
              fmt::format("of {} seeds with a spatial spectrum", dominant.of)));
    add_power_law(rows, "6",
                  "distances between plugs, the seeds pooled, look power-law distributed",
                  ensemble.pooled.distances.fit, "/pooled/distances/fit");
    const char* spectrum = "(literature) the pooled spectrum in time goes as f^-4/3";
    add_section(rows, "-", spectrum, "/pooled/time_spectrum", ensemble.pooled.time_spectrum,
                [&](std::vector<ClaimRow>& out, const PooledSpectrum& t) {
                    add_time_slope(out, spectrum, t.slope, t.vs_four_thirds,
                                   "/pooled/time_spectrum/slope",
                                   "/pooled/time_spectrum/vs_four_thirds");
                });
    return rows;
}

const char* tone_class(VerdictTone tone) {
    switch (tone) {
        case VerdictTone::Supported:
            return "supported";
        case VerdictTone::NotSupported:
            return "not-supported";
        case VerdictTone::Inconclusive:
            return "inconclusive";
        case VerdictTone::Measured:
            return "measured";
        case VerdictTone::Unavailable:
            return "unavailable";
    }
    return "measured";
}

}  // namespace granpipe
