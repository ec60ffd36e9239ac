#include "run/ensemble.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <limits>
#include <mutex>
#include <optional>
#include <thread>

#include "analysis/ensemble.hpp"
#include "analysis/log_histogram.hpp"
#include "analysis/power_law_analysis.hpp"
#include "analysis/spectrum.hpp"
#include "core/error.hpp"
#include "run/analysis_figures.hpp"
#include "run/config_record.hpp"
#include "run/report_html.hpp"
#include "run/result_file.hpp"
#include "run/run_driver.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;
namespace ga = granpipe::analysis;

namespace {

/// A per-seed scalar observable: its name in ensemble.json and its value in a seed's
/// analysis.
struct Observable {
    const char* name;
    SeedValue (*measure)(const AnalysisReport&);
};

SeedValue seed_value(double v) {
    return SeedValue::measured(v);
}
SeedValue seed_value(std::int64_t v) {
    return SeedValue::count(v);
}
SeedValue seed_value(std::size_t v) {
    return SeedValue::count(static_cast<std::int64_t>(v));
}
SeedValue seed_value(const std::optional<double>& v) {
    return v ? SeedValue::measured(*v) : SeedValue::none();
}

/// The value at `path` (a chain of members) inside `section`, if the section is available.
template <typename Part, typename... Members>
SeedValue observed(const Section<Part>& section, Members... path) {
    if (!section.available()) return SeedValue::none();
    return seed_value((*section.*....*path));
}

const std::vector<Observable>& observables() {
    using A = const AnalysisReport&;
    using T = ga::Transition;
    using S = ga::SeriesStatistics;
    using P = PlugsSection;
    using V = PlugVelocities;
    static const std::vector<Observable> list{
        {"departure_step", [](A a) { return observed(a.transition, &T::departure_step); }},
        {"peak_step", [](A a) { return observed(a.transition, &T::peak_step); }},
        {"peak_e_kin_J", [](A a) { return observed(a.transition, &T::peak_e_kin); }},
        {"plateau_e_kin_J",
         [](A a) { return observed(a.transition, &T::plateau_e_kin, &S::mean); }},
        {"plateau_e_kin_relative_fluctuation",
         [](A a) { return observed(a.transition, &T::plateau_e_kin, &S::relative_fluctuation); }},
        {"plateau_e_rot_J",
         [](A a) { return observed(a.transition, &T::plateau_e_rot, &S::mean); }},
        {"plateau_rot_over_kin",
         [](A a) { return observed(a.transition, &T::plateau_rot_over_kin, &S::mean); }},
        {"plugs_per_sample",
         [](A a) { return observed(a.plugs, &P::count_per_sample, &ga::SampleSummary::mean); }},
        {"plug_length_m",
         [](A a) { return observed(a.plugs, &P::length_m, &ga::SampleSummary::mean); }},
        {"plug_velocity_m_s", [](A a) { return observed(a.plugs, &P::velocity, &V::plug_m_s); }},
        {"pattern_velocity_m_s",
         [](A a) {
             return observed(a.plugs, &P::velocity, &V::pattern_m_s, &ga::SampleSummary::median);
         }},
        {"com_velocity_m_s", [](A a) { return observed(a.plugs, &P::velocity, &V::com_m_s); }},
        {"merges", [](A a) { return observed(a.plugs, &P::events, &PlugEvents::merges); }},
        {"splits", [](A a) { return observed(a.plugs, &P::events, &PlugEvents::splits); }},
        {"mean_distance_m",
         [](A a) {
             return observed(a.distances, &DistancesSection::summary_m, &ga::SampleSummary::mean);
         }},
        {"spatial_peak_p_global",
         [](A a) { return observed(a.spatial_spectrum, &ga::SpatialSpectrum::p_global); }},
        {"time_spectrum_alpha",
         [](A a) {
             if (!a.time_spectrum.available()) return SeedValue::none();
             return observed(a.time_spectrum->slope, &ga::SpectralSlope::alpha);
         }},
        {"profile_relative_curvature",
         [](A a) {
             return observed(a.velocity_profile, &ga::VelocityProfile::relative_curvature);
         }},
    };
    return list;
}

/// The values of the seeds that have the observable.
std::vector<double> present_values(const std::vector<SeedValue>& values) {
    std::vector<double> v;
    for (const SeedValue& x : values)
        if (x.value) v.push_back(*x.value);
    return v;
}

ObservableSummary summary_of(const std::vector<double>& v) {
    if (v.size() < 2)
        return {v.size(), v.empty() ? std::numeric_limits<double>::quiet_NaN() : v[0], {}, {}};
    const ga::EnsembleSummary s = ga::ensemble_summary(v);
    return {s.n, s.mean, s.stddev, s.standard_error};
}

void pooled_figures(const fs::path& dir, const EnsembleResult& e) {
    const fs::path out = dir / run_files::kFigures;
    fs::create_directories(out);
    const PooledResults& p = e.pooled;
    try {
        draw_distance_figure(p.distances,
                             fmt::format("Distances between plugs, {} seeds pooled", e.n_seeds),
                             out / "plug_distances_pooled.png");
        if (const PooledSpectrum* t = p.time_spectrum.get()) {
            draw_time_spectrum_figure(
                t->psd.frequency_hz, t->psd.power, t->slope.get(),
                fmt::format("Spectrum in time, averaged over {} seeds", e.n_seeds),
                out / "time_spectrum_pooled.png");
        }
    } catch (const std::exception& ex) {
        std::fprintf(stderr, "granpipe: warning: ensemble figures: %s\n", ex.what());
    }
}

/// The decorrelated distances of independent seeds, pooled, with one CSN fit.
DistanceSet pooled_distances(const std::vector<AnalysisReport>& analyses,
                             const AnalysisOptions& o) {
    DistanceSet pooled;
    std::vector<double> d;
    for (const AnalysisReport& a : analyses) {
        if (!a.distances.available() || !a.distances->values_m) continue;
        const std::vector<double>& v = *a.distances->values_m;
        d.insert(d.end(), v.begin(), v.end());
        pooled.pipe_length_m = a.distances->pipe_length_m;
    }
    pooled.n = d.size();
    if (d.size() >= 2) pooled.log_histogram = ga::log_histogram(d);
    if (d.size() >= o.min_tail) {
        ga::PowerLawAnalysisParams p;
        p.fit.min_tail = o.min_tail;
        p.gof.n_bootstrap = o.n_bootstrap;
        p.gof.seed = o.bootstrap_seed;
        p.xmax = pooled.pipe_length_m;
        pooled.fit = computed_section([&] { return ga::analyze_power_law(d, p); });
    } else {
        pooled.fit = Section<ga::PowerLawAnalysis>::unavailable(
            fmt::format("{} pooled distances, fewer than {}", d.size(), o.min_tail));
    }
    pooled.values_m = std::move(d);
    return pooled;
}

/// The seeds' Welch PSDs averaged ordinate by ordinate, and fitted again.
Section<PooledSpectrum> pooled_spectrum(const std::vector<AnalysisReport>& analyses) {
    PooledSpectrum ts;
    std::vector<double>& f = ts.psd.frequency_hz;
    std::vector<double>& power = ts.psd.power;
    double f_top_sum = 0.0;
    for (const AnalysisReport& a : analyses) {
        const TimeSpectrumSection* t = a.time_spectrum.get();
        if (t == nullptr) continue;
        const std::vector<double>& fa = t->psd.frequency_hz;
        const std::vector<double>& pa = t->psd.power;
        if (ts.seeds == 0) {
            f = fa;
            power = pa;
        } else if (fa.size() == f.size() && pa.size() == power.size()) {
            for (std::size_t i = 0; i < power.size(); ++i) power[i] += pa[i];
        } else {
            continue;
        }
        f_top_sum += t->f_top_hz;
        ++ts.seeds;
    }
    if (ts.seeds == 0 || f.size() < 8)
        return Section<PooledSpectrum>::unavailable("no time spectra in the seeds' analyses");
    for (double& p : power) p /= static_cast<double>(ts.seeds);
    ga::Psd psd;
    psd.frequency_hz = f;
    psd.power = power;
    psd.df_hz = f[1] - f[0];
    psd.segment_length = 2 * (f.size() - 1);
    // The straight part below the grain passage, as each seed fits it (analysis.md).
    ga::StraightRangeParams sp;
    sp.f_top_hz = f_top_sum / static_cast<double>(ts.seeds);
    try {
        const ga::SpectralSlope s = ga::fit_spectral_slope_straight(psd, sp);
        ts.slope = s;
        ts.vs_four_thirds = ga::compare_with_four_thirds(s);
    } catch (const InputError& ex) {
        ts.slope = Section<ga::SpectralSlope>::unavailable(ex.what());
    }
    return ts;
}

}  // namespace

EnsembleResult pool_analyses(const std::vector<AnalysisReport>& analyses,
                             const AnalysisOptions& o) {
    EnsembleResult e;
    e.n_seeds = analyses.size();
    for (const AnalysisReport& a : analyses) e.seeds.push_back(a.run.seed);
    if (!analyses.empty()) {
        e.scenario = analyses.front().run.scenario;
        e.steps = analyses.front().run.steps;
        e.radius_distribution = analyses.front().run.radius_distribution;
    }
    for (const Observable& observable : observables()) {
        std::vector<SeedValue>& values = e.per_seed[observable.name];
        for (const AnalysisReport& a : analyses) values.push_back(observable.measure(a));
        e.summary.observables[observable.name] = summary_of(present_values(values));
    }
    DominantSeeds& dominant = e.summary.dominant_wavelength_seeds;
    for (const AnalysisReport& a : analyses) {
        if (!a.spatial_spectrum.available()) continue;
        ++dominant.of;
        dominant.dominant += a.spatial_spectrum->dominant ? 1 : 0;
    }
    e.pooled.distances = pooled_distances(analyses, o);
    e.pooled.time_spectrum = pooled_spectrum(analyses);
    return e;
}

void check_ensemble_seeds(std::uint64_t first_seed, std::size_t seeds) {
    if (seeds < 1) throw InputError("--seeds must be at least 1");
    if (seeds - 1 > kLargestEnsembleSeed - first_seed)
        throw InputError(fmt::format(
            "--first-seed {} with --seeds {}: every seed must lie in 0 .. 2^64 - 1 (the last "
            "would be {} + {})",
            first_seed, seeds, first_seed, seeds - 1));
}

EnsembleResult run_ensemble(const EnsembleRequest& rq) {
    if (rq.jobs < 1) throw InputError("--jobs must be at least 1");
    check_ensemble_seeds(rq.first_seed, rq.seeds);
    fs::create_directories(rq.directory);
    std::vector<AnalysisReport> analyses(rq.seeds);
    std::vector<std::string> errors(rq.seeds);
    std::atomic<std::size_t> next{0};
    std::mutex print;
    auto worker = [&] {
        for (std::size_t k = next++; k < rq.seeds; k = next++) {
            const std::uint64_t seed = rq.first_seed + k;
            try {
                RunRequest r;
                r.config = rq.config;
                r.config.scenario.seed = seed;
                r.directory = rq.directory / seed_directory_name(seed);
                fs::create_directories(r.directory);
                r.quiet = true;
                r.figures = false;
                r.analysis_options = rq.per_seed;
                const RunOutcome out = execute_run(r);
                if (out.exit_code != 0) throw InputError(fmt::format("seed {} interrupted", seed));
                if (!out.post_run.report)
                    throw InputError("the analysis failed: " + out.post_run.analysis_failure);
                analyses[k] = *out.post_run.report;
                if (!rq.quiet) {
                    std::lock_guard lock(print);
                    std::fprintf(stderr, "granpipe ensemble: seed %llu done (%.1f s)\n",
                                 static_cast<unsigned long long>(seed), out.wall_s);
                }
            } catch (const std::exception& ex) {
                errors[k] = ex.what();
            }
        }
    };
    std::vector<std::thread> pool;
    for (std::size_t j = 0; j < std::min(rq.jobs, rq.seeds); ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    for (std::size_t k = 0; k < rq.seeds; ++k) {
        if (!errors[k].empty())
            throw InputError(fmt::format("seed {}: {}", rq.first_seed + k, errors[k]));
    }
    EnsembleResult e = pool_analyses(analyses, rq.pooled);
    e.directory = rq.directory.string();
    e.granpipe_version = GRANPIPE_VERSION;
    nlohmann::json config = config_record(rq.config);
    config.erase("scenario.seed");  // replaced in each run: the seeds are in "seeds"
    e.config = config;
    write_result_file(rq.directory / kEnsembleFile, e, 1);
    if (rq.figures) pooled_figures(rq.directory, e);
    try {
        write_report(rq.directory, ReportKind::Ensemble);
    } catch (const std::exception& ex) {
        std::fprintf(stderr, "granpipe: warning: no %s: %s\n", kReportFile, ex.what());
    }
    return e;
}

namespace {

/// The values of the seeds that have the observable.
struct Sample {
    std::vector<double> values;
    bool constant() const {
        double spread = 0.0;
        for (double v : values) spread += (v - values[0]) * (v - values[0]);
        return spread == 0.0;
    }
};

ComparedSide side_of(const EnsembleResult& e) {
    return {e.scenario, e.n_seeds, e.directory, e.granpipe_version};
}

/// What differs between the two sides: every scenario key, the seeds, the versions, and
/// the observables that differ significantly (`measured`).
EnsembleDifferences differences_between(const EnsembleResult& a, const EnsembleResult& b,
                                        const std::vector<std::string>& measured) {
    EnsembleDifferences d;
    std::vector<std::string> unrecorded;
    if (!a.config) unrecorded.push_back("a");
    if (!b.config) unrecorded.push_back("b");
    if (unrecorded.empty()) {
        d.config = config_differences(*a.config, *b.config);
    } else {
        d.config = nullptr;
        d.config_not_recorded_by = unrecorded;  // ensemble.json from an older granpipe
    }
    std::vector<std::uint64_t> shared;
    for (const std::uint64_t s : a.seeds)
        if (std::find(b.seeds.begin(), b.seeds.end(), s) != b.seeds.end()) shared.push_back(s);
    d.seeds = {a.seeds, b.seeds, shared, a.seeds == b.seeds};
    d.granpipe_version = {a.granpipe_version, b.granpipe_version,
                          a.granpipe_version == b.granpipe_version};
    d.measured = measured;
    return d;
}

}  // namespace

ComparisonResult compare_ensembles(const EnsembleResult& a, const EnsembleResult& b,
                                   double significance) {
    ComparisonResult out;
    for (const auto& [name, va] : a.per_seed) {
        const auto vb = b.per_seed.find(name);
        if (vb == b.per_seed.end()) continue;
        const Sample x{present_values(va)}, y{present_values(vb->second)};
        if (x.values.size() < 2 || y.values.size() < 2) continue;
        if (x.constant() && y.constant()) continue;  // constant in both: no test
        auto t = extended<ObservableTest>(ga::welch_t_test(x.values, y.values));
        t.test = "welch_t";
        t.mean_a = ga::ensemble_summary(x.values).mean;
        t.mean_b = ga::ensemble_summary(y.values).mean;
        out.tests[name] = t;
    }
    const std::vector<double> da = a.pooled.distances.values_m.value_or(std::vector<double>{});
    const std::vector<double> db = b.pooled.distances.values_m.value_or(std::vector<double>{});
    if (da.size() >= 2 && db.size() >= 2) {
        auto t = extended<ObservableTest>(ga::ks_two_sample(da, db));
        t.test = "ks_two_sample";
        t.n_a = da.size();
        t.n_b = db.size();
        out.tests["distance_distribution"] = t;
    }
    const std::size_t k = out.tests.size();
    const double per_test = k > 0 ? significance / static_cast<double>(k) : significance;
    for (auto& [name, t] : out.tests) {
        t.different_bonferroni = t.p_value < per_test;
        if (t.different_bonferroni) out.differing.push_back(name);
    }
    out.granpipe_version = GRANPIPE_VERSION;
    out.a = side_of(a);
    out.b = side_of(b);
    out.differences = differences_between(a, b, out.differing);
    out.n_tests = k;
    out.family_significance = significance;
    out.per_test_significance = per_test;
    out.different = !out.differing.empty();
    out.method =
        "Welch t on per-seed values, two-sample KS on pooled plug distances; Bonferroni: "
        "an observable differs if p < family_significance / n_tests";
    return out;
}

}  // namespace granpipe
