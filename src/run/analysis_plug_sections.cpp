#include "run/analysis_plug_sections.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/log_histogram.hpp"
#include "analysis/pattern_velocity.hpp"
#include "analysis/plug_tracking.hpp"
#include "analysis/plugs.hpp"
#include "analysis/power_law_analysis.hpp"
#include "analysis/stats.hpp"
#include "core/error.hpp"
#include "run/samplers.hpp"

namespace granpipe {

namespace ga = granpipe::analysis;

// ---- 2. plugs ---------------------------------------------------------------------

PlugChannel plug_channel(const RunData& run) {
    return {free_width_m(run.config), grain_radius_moments(run)};
}

double dense_packing_phi(const PlugChannel& channel) {
    const RadiusMoments& r = channel.radius;
    return ga::dense_packing_fraction(channel.free_width_m, r.mean_m, r.mean_square_m2);
}

namespace {

/// The plug criterion: ga::dense_plug_params of the run's channel with `dense_fraction`,
/// unless a threshold was given.
ga::PlugParams plug_params(const PlugChannel& channel, double bin_width_m, const AnalysisOptions& o,
                           double dense_fraction) {
    const RadiusMoments& r = channel.radius;
    ga::PlugParams p = ga::dense_plug_params(channel.free_width_m, r.mean_m, r.mean_square_m2,
                                             bin_width_m, dense_fraction, o.min_plug_diameters);
    if (o.plug_threshold > 0.0) p.threshold = o.plug_threshold;
    return p;
}

ga::PlugParams plug_params(const PlugChannel& channel, double bin_width_m,
                           const AnalysisOptions& o) {
    return plug_params(channel, bin_width_m, o, o.dense_fraction);
}

}  // namespace

PlugsSection plugs_section(const PlugChannel& channel, const DensitySeries& all,
                           const DensitySeries& f, const AnalysisOptions& o) {
    if (f.n_samples() < 2) throw InputError("fewer than 2 density samples in the plug regime");
    const ga::PlugParams pp = plug_params(channel, f.bin_width_m, o);
    std::vector<double> counts, lengths, grains, phis;
    for (const auto& phi : f.phi) {
        const auto plugs = ga::find_plugs(phi, f.bin_width_m, pp);
        counts.push_back(static_cast<double>(plugs.size()));
        for (const auto& p : plugs) {
            lengths.push_back(p.length_m);
            grains.push_back(p.grains);
            phis.push_back(p.mean_phi);
        }
    }
    const ga::PlugTracking tr = ga::track_plugs(f, pp);
    PlugsSection j;
    const double phi_max = dense_packing_phi(channel);
    j.criterion = {pp, phi_max,
                   fmt::format("a bin of width {:.4g} m is dense if phi >= {:.4g} ({}); runs of "
                               "dense bins with gaps of at most {} bin merged; plugs shorter "
                               "than {} bins ({} grain diameters) dropped",
                               f.bin_width_m, pp.threshold,
                               o.plug_threshold > 0.0
                                   ? std::string("given")
                                   : fmt::format("{} x the dense packing {:.4g} of touching lanes",
                                                 o.dense_fraction, phi_max),
                               pp.merge_gap_bins, pp.min_bins, o.min_plug_diameters)};
    // The first sample (the homogeneous initial state of a fresh run) is no plug regime:
    // the criterion must find nothing there.
    j.first_sample = {all.step.front(), ga::find_plugs(all.phi.front(), all.bin_width_m, pp).size(),
                      ga::mean(all.phi.front())};
    j.samples = f.n_samples();
    j.count_per_sample = ga::summarise_sample(counts);
    j.length_m = ga::summarise_sample(lengths);
    j.grains = ga::summarise_sample(grains);
    j.mean_phi = ga::summarise_sample(phis);
    // The plugs of the last sample, with the velocity of the track each belongs to.
    j.last_sample.step = f.step.back();
    for (const auto& p : ga::find_plugs(f.phi.back(), f.bin_width_m, pp)) {
        LastSamplePlug q{p.centre_m, p.length_m, p.grains, p.mean_phi, {}, {}};
        double best = std::numeric_limits<double>::infinity();
        for (const auto& t : tr.tracks) {
            if (t.time_s.back() != f.time_s.back()) continue;
            const double d =
                std::fabs(ga::minimal_image(t.position_m.back() - p.centre_m, f.pipe_length_m()));
            if (d < best) {
                best = d;
                q.velocity_m_s = t.mean_velocity_m_s;
                q.track_id = t.id;
            }
        }
        j.last_sample.plugs.push_back(q);
    }
    std::vector<double> life_all, life_done, track_v;
    for (const auto& t : tr.tracks) {
        if (t.time_s.size() < 2) continue;
        life_all.push_back(t.lifetime_s);
        if (!t.censored) life_done.push_back(t.lifetime_s);
        if (std::isfinite(t.mean_velocity_m_s)) track_v.push_back(t.mean_velocity_m_s);
    }
    j.tracking = {ga::summarise(tr), ga::summarise_sample(life_all),
                  ga::summarise_sample(life_done), ga::summarise_sample(track_v)};
    j.velocity = {tr.plug_velocity_m_s,
                  tr.plug_velocity_error_m_s,
                  tr.com_velocity_m_s,
                  tr.relative_velocity_m_s,
                  tr.plug_velocity_m_s / tr.com_velocity_m_s,
                  ga::summarise(ga::pattern_velocity(f))};
    j.events = {tr.n_merges, tr.n_splits, tr.n_nucleations, tr.n_dissolutions};
    return j;
}

namespace {

// ---- 3. distances -----------------------------------------------------------------

/// Neighbour distances of the plugs of every `stride`-th density sample.
struct Distances {
    std::vector<double> values_m;
    std::size_t samples_used = 0;
    double plugs_per_sample = 0.0;  ///< over the samples used
};

Distances decorrelated_distances(const DensitySeries& f, std::size_t stride,
                                 const ga::PlugParams& pp) {
    Distances d;
    std::size_t plugs = 0;
    for (std::size_t s = 0; s < f.n_samples(); s += stride) {
        const auto found = ga::find_plugs(f.phi[s], f.bin_width_m, pp);
        const auto ds = ga::plug_distances(found, f.pipe_length_m());
        d.values_m.insert(d.values_m.end(), ds.begin(), ds.end());
        plugs += found.size();
        ++d.samples_used;
    }
    d.plugs_per_sample = static_cast<double>(plugs) / static_cast<double>(d.samples_used);
    return d;
}

/// The CSN assessment of the distances (claim 6), or why it cannot be made.
Section<ga::PowerLawAnalysis> distance_fit(const std::vector<double>& d, double pipe_length_m,
                                           const AnalysisOptions& o, std::size_t n_bootstrap) {
    return computed_section([&] {
        ga::PowerLawAnalysisParams p;
        p.fit.min_tail = o.min_tail;
        p.gof.n_bootstrap = n_bootstrap;
        p.gof.seed = o.bootstrap_seed;
        p.xmax = pipe_length_m;
        if (d.size() < o.min_tail) {
            throw InputError(
                fmt::format("{} decorrelated distances, fewer than the {} a power-law fit needs "
                            "(pool seeds: granpipe ensemble)",
                            d.size(), o.min_tail));
        }
        return ga::analyze_power_law(d, p);
    });
}

/// The verdict of a distance fit, as a row of the threshold scan shows it.
Section<ScanFit> scan_fit(const Section<ga::PowerLawAnalysis>& fit) {
    if (!fit.available()) return Section<ScanFit>::unavailable(fit.reason());
    return ScanFit{fit->verdict,
                   fit->power_law.alpha,
                   fit->power_law.xmin,
                   fit->power_law.n_tail,
                   fit->tail_decades,
                   fit->goodness_of_fit.p_value,
                   fit->vs_exponential.favoured,
                   fit->vs_lognormal.favoured};
}

/// Claim 6 under other plug criteria: does the verdict depend on the threshold?
ThresholdScan threshold_scan(const PlugChannel& channel, const DensitySeries& f, std::size_t stride,
                             const AnalysisOptions& o) {
    ThresholdScan scan;
    scan.bootstrap = std::min(o.scan_bootstrap, o.n_bootstrap);
    for (double fraction : o.scan_dense_fractions) {
        AnalysisOptions derived = o;
        derived.plug_threshold = 0.0;
        const ga::PlugParams pp = plug_params(channel, f.bin_width_m, derived, fraction);
        const Distances d = decorrelated_distances(f, stride, pp);
        scan.rows.push_back(
            {fraction, pp.threshold, d.plugs_per_sample, d.values_m.size(),
             scan_fit(distance_fit(d.values_m, f.pipe_length_m(), o, scan.bootstrap))});
    }
    return scan;
}

}  // namespace

DistancesSection distances_section(const PlugChannel& channel, const DensitySeries& f,
                                   std::size_t lag_samples, bool decorrelated,
                                   const AnalysisOptions& o) {
    if (f.n_samples() < 2) throw InputError("fewer than 2 density samples in the plug regime");
    const ga::PlugParams pp = plug_params(channel, f.bin_width_m, o);
    const std::size_t stride = std::max<std::size_t>(1, lag_samples);
    const Distances dist = decorrelated_distances(f, stride, pp);
    const std::vector<double>& d = dist.values_m;
    const std::int64_t dstep = f.n_samples() >= 2 ? f.step[1] - f.step[0] : 0;
    DistancesSection j;
    j.decorrelation = {
        fmt::format("first lag where the bin-averaged autocorrelation of phi drops below {:.4g}",
                    o.decorrelation_level),
        stride, static_cast<std::int64_t>(stride) * dstep, decorrelated};
    j.samples_used = dist.samples_used;
    j.threshold = pp.threshold;
    j.n = d.size();
    j.pipe_length_m = f.pipe_length_m();
    j.summary_m = ga::summarise_sample(d);
    if (o.keep_distance_values) j.values_m = d;
    if (d.size() >= 2) j.log_histogram = ga::log_histogram(d);
    j.fit = distance_fit(d, f.pipe_length_m(), o, o.n_bootstrap);
    j.threshold_scan = threshold_scan(channel, f, stride, o);
    return j;
}

}  // namespace granpipe
