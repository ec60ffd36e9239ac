#include "run/analysis_report.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/autocorrelation.hpp"
#include "analysis/jam.hpp"
#include "analysis/plug_tracking.hpp"
#include "analysis/spatial_spectrum.hpp"
#include "analysis/spectrum.hpp"
#include "analysis/stats.hpp"
#include "analysis/transition.hpp"
#include "analysis/velocity_profile.hpp"
#include "core/error.hpp"
#include "run/analysis_inputs.hpp"
#include "run/analysis_plug_sections.hpp"
#include "run/result_file.hpp"
#include "run/run_data.hpp"
#include "run/run_files.hpp"
#include "run/samplers.hpp"

namespace granpipe {

namespace fs = std::filesystem;
namespace ga = granpipe::analysis;

namespace {

/// Whether `step` is one of the plug regime's: from the kinetic-energy peak (or the later
/// half of the record) to the last state seen flowing (all of the record unless the run
/// jammed; end_step -1 if it never flowed).
bool in_regime(std::int64_t step, const Regime& r) {
    return step >= r.start_step && step <= r.end_step;
}

/// The energy record up to and including end_step.
EnergySeries energies_until(const EnergySeries& e, std::int64_t end_step) {
    EnergySeries out;
    for (std::size_t i = 0; i < e.step.size() && e.step[i] <= end_step; ++i) {
        out.step.push_back(e.step[i]);
        out.time_s.push_back(e.time_s[i]);
        out.e_kin.push_back(e.e_kin[i]);
        out.e_rot.push_back(e.e_rot[i]);
        out.e_axial.push_back(e.e_axial[i]);
        out.e_transverse.push_back(e.e_transverse[i]);
    }
    return out;
}

/// Whether the run jammed, from the grains at rest in its snapshots and final state; a
/// jammed run's regime ends at the last state seen flowing.
Section<FlowSection> flow_section(const RestingStates& resting, double rest_speed_m_s,
                                  Regime& regime) {
    if (resting.step.empty())
        return Section<FlowSection>::unavailable(
            "no snapshots and no final.csv: grains at rest cannot be counted");
    auto j = extended<FlowSection>(ga::detect_jam(resting.step, resting.fraction));
    const ga::JamDetection& jam = j;
    j.rest_speed_m_s = rest_speed_m_s;
    if (jam.jammed) {
        regime.end_step = jam.flowing_until_step;
        j.criterion = jam.flowing_until_step >= 0
                          ? fmt::format(
                                "jammed: from step {} on, at least {:.0f} % of the grains move "
                                "slower than {:.3g} m/s; flow statistics use the samples up to "
                                "step {}, the last state seen flowing",
                                jam.jammed_from_step, 100.0 * jam.jammed_fraction, rest_speed_m_s,
                                jam.flowing_until_step)
                          : fmt::format(
                                "jammed: in every state at least {:.0f} % of the grains move "
                                "slower than {:.3g} m/s; no flow to measure",
                                100.0 * jam.jammed_fraction, rest_speed_m_s);
    } else {
        j.criterion = fmt::format(
            "flowing: in the last state fewer than {:.0f} % of the grains move slower than "
            "{:.3g} m/s",
            100.0 * jam.jammed_fraction, rest_speed_m_s);
    }
    return j;
}

// ---- 1. transition ----------------------------------------------------------------

TransitionSection transition_section(const RunData& run, const EnergySeries& e, Regime& regime) {
    ga::TransitionParams p;
    p.total_mass_kg = run.total_grain_mass_kg;
    p.gravity_m_s2 = run.config.integration.gravity_m_s2;
    const ga::Transition t = ga::detect_transition(e.step, e.time_s, e.e_kin, e.e_rot, p);
    auto j = extended<TransitionSection>(t);
    j.criterion = fmt::format(
        "departure: first sample with e_kin < (1 - {}) * 1/2 M (g t)^2 for {} consecutive samples; "
        "peak: maximum of e_kin; plateau: t >= t_peak + {} (t_end - t_peak)",
        p.tolerance, p.min_consecutive, p.settle_fraction);
    j.total_grain_mass_kg = p.total_mass_kg;
    j.first_contact_step = ga::first_contact_step(e.step, e.e_transverse);
    if (t.departed) {
        regime.start_step = t.peak_step;
        regime.criterion = "density samples at or after the kinetic-energy peak";
    }
    return j;
}

// ---- decorrelation of the density field -------------------------------------------

struct DensityDecorrelation {
    std::size_t lag_samples = 1;
    bool reached = false;
    std::vector<double> rho;  ///< bin-averaged autocorrelation of phi
};

DensityDecorrelation density_decorrelation(const DensitySeries& f, double level) {
    DensityDecorrelation d;
    const std::size_t n = f.n_samples(), nb = f.n_bins();
    if (n < 4) return d;
    d.rho.assign(n / 2, 0.0);
    std::vector<double> series(n);
    std::size_t used = 0;
    for (std::size_t b = 0; b < nb; ++b) {
        for (std::size_t s = 0; s < n; ++s) series[s] = f.phi[s][b];
        if (ga::variance(series) <= 0.0) continue;
        const std::vector<double> r = ga::autocorrelation(series);
        for (std::size_t k = 0; k < d.rho.size(); ++k) d.rho[k] += r[k];
        ++used;
    }
    if (used == 0) return d;
    for (double& r : d.rho) r /= static_cast<double>(used);
    d.lag_samples = d.rho.size();
    for (std::size_t k = 1; k < d.rho.size(); ++k) {
        if (d.rho[k] < level) {
            d.lag_samples = k;
            d.reached = true;
            break;
        }
    }
    return d;
}

// ---- 4. spatial spectrum -----------------------------------------------------------

SpatialSection spatial_section(const DensitySeries& f, const DensityDecorrelation& dec) {
    ga::SpatialPeakParams p;
    const double m = static_cast<double>(f.n_samples()) /
                     static_cast<double>(std::max<std::size_t>(1, dec.lag_samples));
    p.effective_samples = std::max(1.0, m);
    auto j = extended<SpatialSection>(ga::spatial_power_spectrum(f.phi, f.bin_width_m, p));
    j.effective_samples = p.effective_samples;
    j.test = fmt::format(
        "largest ordinate m* against the mean of {} neighbours each side; F(2M, 2 n_nb M) with M = "
        "{:.1f} "
        "decorrelated profiles; global p = 1-(1-p_local)^K over the K candidate modes; dominant if "
        "p_global < {}",
        p.neighbours, p.effective_samples, p.significance);
    return j;
}

// ---- 5. spectrum in time -----------------------------------------------------------

TimeSpectrumSection time_spectrum_section(double mean_radius_m, const WindowSeries& w,
                                          const Regime& regime, double com_velocity_m_s,
                                          const AnalysisOptions& o) {
    std::vector<std::vector<double>> counts(w.count.size());
    std::vector<double> t;
    for (std::size_t i = 0; i < w.step.size(); ++i) {
        if (!in_regime(w.step[i], regime)) continue;
        t.push_back(w.time_s[i]);
        for (std::size_t k = 0; k < w.count.size(); ++k) counts[k].push_back(w.count[k][i]);
    }
    if (t.size() < 64)
        throw InputError(
            fmt::format("{} window samples after the transition, fewer than 64", t.size()));
    const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
    ga::Psd avg;
    for (std::size_t k = 0; k < counts.size(); ++k) {
        const ga::Psd p = ga::welch_psd(counts[k], dt);
        if (k == 0) {
            avg = p;
        } else {
            for (std::size_t i = 0; i < avg.power.size(); ++i) avg.power[i] += p.power[i];
            avg.n_segments += p.n_segments;
        }
    }
    for (double& v : avg.power) v /= static_cast<double>(counts.size());
    TimeSpectrumSection j;
    j.window_length_m = w.window_length_m;
    j.windows = counts.size();
    j.samples = t.size();
    j.dt_s = dt;
    j.first_step = regime.start_step;
    j.psd = avg;
    const ga::SlopeRangeParams lp;
    j.local_slope = ga::local_slopes(avg, avg.frequency_hz.at(1 + lp.skip_low_bins),
                                     avg.frequency_hz.back(), lp.bins_per_decade, lp.window_bins);
    // Grains of diameter 2<r> passing the window at the flow velocity put a bump into the
    // spectrum around v / 2<r> (60 Hz in the default run), starting near half of it.
    const double passage_hz = std::fabs(com_velocity_m_s) / (2.0 * mean_radius_m);
    j.com_velocity_m_s = com_velocity_m_s;
    j.grain_passage_hz = passage_hz;
    ga::StraightRangeParams sp;
    sp.f_top_hz = passage_hz / o.passage_margin;
    j.f_top_hz = sp.f_top_hz;
    j.slope = computed_section([&] {
        if (!std::isfinite(passage_hz) || !(passage_hz > 0.0))
            throw InputError("no flow velocity, no grain passage frequency to fit below");
        auto s = extended<SlopeFit>(ga::fit_spectral_slope_straight(avg, sp));
        s.criterion = fmt::format(
            "straight part below f_top = grain passage / {} (v / 2<r> = {:.3g} Hz): grown down "
            "from f_top while each half-decade window's local alpha stays within {} of the fit",
            o.passage_margin, passage_hz, sp.tolerance);
        return s;
    });
    if (j.slope.available()) j.vs_four_thirds = ga::compare_with_four_thirds(*j.slope);
    return j;
}

// ---- 6. velocity profile -----------------------------------------------------------

ProfileSection profile_section(const ProfileSeries& p, const Regime& regime) {
    const std::size_t nb = p.vx_m_s.empty() ? 0 : p.vx_m_s.front().size();
    const double h = (p.y_hi_m - p.y_lo_m) / static_cast<double>(std::max<std::size_t>(nb, 1));
    std::vector<double> y, v;
    std::size_t samples = 0;
    for (std::size_t s = 0; s < p.step.size(); ++s) {
        if (!in_regime(p.step[s], regime)) continue;
        ++samples;
        for (std::size_t b = 0; b < nb; ++b) {
            if (p.count[s][b] <= 0) continue;
            y.push_back(p.y_lo_m + (static_cast<double>(b) + 0.5) * h);
            v.push_back(p.vx_m_s[s][b]);
        }
    }
    ga::VelocityProfileParams vp;
    vp.y_min_m = p.y_lo_m;
    vp.y_max_m = p.y_hi_m;
    vp.n_bins = nb;
    return {ga::velocity_profile(y, v, vp), samples, regime.start_step,
            "per-sample bin means of profile.csv pooled; error bars from their scatter over "
            "samples"};
}

}  // namespace

AnalysisReport analyze_run_directory(const fs::path& dir, const AnalysisOptions& o) {
    const RunData run = open_run(dir);
    const Config& c = run.config;
    // Every input is read first: a file that is unreadable or malformed is an input error
    // naming it; a run too short for a section only leaves that section without data.
    const EnergySeries e = read_energies(run);
    const DensitySeries d = read_density(run);
    const WindowSeries windows = read_windows(run);
    const ProfileSeries profile = read_profile(run);
    const std::int64_t final_step = e.step.empty() ? 0 : e.step.back();
    const PlugChannel channel = plug_channel(run);  // reads final.csv once
    const double rest_speed = ga::rest_speed_m_s(c.integration.gravity_m_s2, channel.radius.mean_m);
    const RestingStates resting = read_resting_fractions(run, final_step, rest_speed);

    AnalysisReport out;
    out.granpipe_version = GRANPIPE_VERSION;
    out.run = {dir.string(),
               c.scenario.name,
               c.scenario.seed,
               final_step,
               c.integration.dt_s,
               c.grains.count,
               c.grains.radius_m,
               c.grains.distribution == RadiusDistribution::Gaussian ? "gaussian" : "monodisperse",
               c.pipe.length_m,
               c.pipe.width_m,
               free_width_m(c),
               run.total_grain_mass_kg};
    out.options = {
        o.plug_threshold > 0.0 ? o.plug_threshold : o.dense_fraction * dense_packing_phi(channel),
        dense_packing_phi(channel),
        o.plug_threshold > 0.0,
        o.dense_fraction,
        o.min_plug_diameters,
        o.scan_dense_fractions,
        o.scan_bootstrap,
        o.n_bootstrap,
        o.bootstrap_seed,
        o.min_tail,
        o.decorrelation_level};

    Regime regime;
    out.flow = flow_section(resting, rest_speed, regime);
    const EnergySeries flowing = energies_until(e, regime.end_step);
    regime.start_step = flowing.step.empty() ? 0 : flowing.step.back() / 2;
    regime.criterion = "no transition detected: the later half of the run";
    out.transition = computed_section([&] { return transition_section(run, flowing, regime); });
    if (regime.end_step < final_step)
        regime.criterion += fmt::format(", up to step {} (the run jammed)", regime.end_step);
    out.regime = {regime.start_step, std::min(regime.end_step, final_step), regime.criterion};

    const DensitySeries f = density_series_between(d, regime.start_step, regime.end_step);
    const std::string no_flow = regime.end_step < 0 ? out.flow->criterion : std::string();
    auto flow_statistic = [&](auto&& fn) {
        using Part = std::decay_t<decltype(fn())>;
        return no_flow.empty() ? computed_section(fn) : Section<Part>::unavailable(no_flow);
    };
    if (f.n_samples() >= 2 || !no_flow.empty()) {
        const DensityDecorrelation dec = density_decorrelation(f, o.decorrelation_level);
        out.plugs = flow_statistic([&] { return plugs_section(channel, d, f, o); });
        out.distances = flow_statistic(
            [&] { return distances_section(channel, f, dec.lag_samples, dec.reached, o); });
        out.spatial_spectrum = flow_statistic([&] { return spatial_section(f, dec); });
    } else {
        const std::string why =
            fmt::format("{} density samples in the regime (steps {}-{})", f.n_samples(),
                        regime.start_step, std::min(regime.end_step, final_step));
        out.plugs = Section<PlugsSection>::unavailable(why);
        out.distances = Section<DistancesSection>::unavailable(why);
        out.spatial_spectrum = Section<SpatialSection>::unavailable(why);
    }
    const double com_velocity = f.n_samples() >= 2
                                    ? ga::com_velocity(f.time_s, f.x_com_m, f.pipe_length_m())
                                    : std::numeric_limits<double>::quiet_NaN();
    out.time_spectrum = flow_statistic([&] {
        return time_spectrum_section(channel.radius.mean_m, windows, regime, com_velocity, o);
    });
    out.velocity_profile = flow_statistic([&] { return profile_section(profile, regime); });
    return out;
}

AnalysisReport write_run_analysis(const fs::path& dir, const AnalysisOptions& o) {
    AnalysisReport report = analyze_run_directory(dir, o);
    write_result_file(dir / run_files::kAnalysis, report, 1);
    return report;
}

}  // namespace granpipe
