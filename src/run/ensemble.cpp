#include "run/ensemble.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <thread>

#include "analysis/ensemble.hpp"
#include "analysis/log_histogram.hpp"
#include "analysis/power_law_analysis.hpp"
#include "analysis/spectrum.hpp"
#include "core/error.hpp"
#include "io/atomic_file.hpp"
#include "run/analysis_figures.hpp"
#include "run/config_record.hpp"
#include "run/run_driver.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;
namespace ga = granpipe::analysis;
using nlohmann::json;

namespace {

constexpr const char* kEnsembleFile = "ensemble.json";

/// Per-seed scalar observables: name -> JSON pointer into analysis.json.
const std::vector<std::pair<std::string, std::string>>& observables() {
    static const std::vector<std::pair<std::string, std::string>> list{
        {"departure_step", "/transition/departure_step"},
        {"peak_step", "/transition/peak_step"},
        {"peak_e_kin_J", "/transition/peak_e_kin"},
        {"plateau_e_kin_J", "/transition/plateau_e_kin/mean"},
        {"plateau_e_kin_relative_fluctuation", "/transition/plateau_e_kin/relative_fluctuation"},
        {"plateau_e_rot_J", "/transition/plateau_e_rot/mean"},
        {"plateau_rot_over_kin", "/transition/plateau_rot_over_kin/mean"},
        {"plugs_per_sample", "/plugs/count_per_sample/mean"},
        {"plug_length_m", "/plugs/length_m/mean"},
        {"plug_velocity_m_s", "/plugs/velocity/plug_m_s"},
        {"pattern_velocity_m_s", "/plugs/velocity/pattern_m_s/median"},
        {"com_velocity_m_s", "/plugs/velocity/com_m_s"},
        {"merges", "/plugs/events/merges"},
        {"splits", "/plugs/events/splits"},
        {"mean_distance_m", "/distances/summary_m/mean"},
        {"spatial_peak_p_global", "/spatial_spectrum/p_global"},
        {"time_spectrum_alpha", "/time_spectrum/slope/alpha"},
        {"profile_relative_curvature", "/velocity_profile/relative_curvature"},
    };
    return list;
}

std::vector<double> numbers(const json& j) {
    std::vector<double> v;
    if (!j.is_array()) return v;
    for (const auto& x : j)
        if (x.is_number()) v.push_back(x.get<double>());
    return v;
}

json summary_or_null(const std::vector<double>& v) {
    if (v.size() < 2)
        return json{{"n", v.size()}, {"mean", v.empty() ? json(nullptr) : json(v[0])}};
    return json(ga::ensemble_summary(v));
}

void pooled_figures(const fs::path& dir, const json& e) {
    const fs::path out = dir / run_files::kFigures;
    fs::create_directories(out);
    const json& p = e["pooled"];
    try {
        if (p["distances"].contains("log_histogram")) {
            draw_distance_figure(
                p["distances"],
                fmt::format("Distances between plugs, {} seeds pooled", e.value("n_seeds", 0)),
                out / "plug_distances_pooled.png");
        }
        if (p["time_spectrum"].value("available", false)) {
            draw_time_spectrum_figure(
                p["time_spectrum"]["psd"], p["time_spectrum"]["slope"],
                fmt::format("Spectrum in time, averaged over {} seeds", e.value("n_seeds", 0)),
                out / "time_spectrum_pooled.png");
        }
    } catch (const std::exception& ex) {
        std::fprintf(stderr, "granpipe: warning: ensemble figures: %s\n", ex.what());
    }
}

}  // namespace

json pool_analyses(const std::vector<json>& analyses, const AnalysisOptions& o) {
    json e;
    e["n_seeds"] = analyses.size();
    json seeds = json::array();
    for (const auto& a : analyses) seeds.push_back(a["run"].value("seed", 0));
    e["seeds"] = seeds;
    if (!analyses.empty()) {
        e["scenario"] = analyses.front()["run"].value("scenario", std::string());
        e["steps"] = analyses.front()["run"].value("steps", 0);
        e["radius_distribution"] =
            analyses.front()["run"].value("radius_distribution", std::string());
    }
    json per_seed, summary;
    for (const auto& [name, pointer] : observables()) {
        json values = json::array();
        for (const auto& a : analyses) {
            const json::json_pointer ptr(pointer);
            values.push_back(a.contains(ptr) && a[ptr].is_number() ? a[ptr] : json(nullptr));
        }
        per_seed[name] = values;
        summary[name] = summary_or_null(numbers(values));
    }
    std::size_t dominant = 0, with_spectrum = 0;
    for (const auto& a : analyses) {
        if (a.contains("spatial_spectrum") && a["spatial_spectrum"].value("available", false)) {
            ++with_spectrum;
            dominant += a["spatial_spectrum"].value("dominant", false) ? 1 : 0;
        }
    }
    summary["dominant_wavelength_seeds"] = json{{"dominant", dominant}, {"of", with_spectrum}};
    e["per_seed"] = per_seed;
    e["summary"] = summary;

    // Distances: the decorrelated samples of independent seeds, pooled.
    std::vector<double> d;
    double length = 0.0;
    for (const auto& a : analyses) {
        if (!a.contains("distances") || !a["distances"].contains("values_m")) continue;
        const auto v = numbers(a["distances"]["values_m"]);
        d.insert(d.end(), v.begin(), v.end());
        length = a["distances"].value("pipe_length_m", length);
    }
    json dj{{"n", d.size()}, {"values_m", d}, {"pipe_length_m", length}};
    if (d.size() >= 2) dj["log_histogram"] = ga::log_histogram(d);
    if (d.size() >= o.min_tail) {
        try {
            ga::PowerLawAnalysisParams p;
            p.fit.min_tail = o.min_tail;
            p.gof.n_bootstrap = o.n_bootstrap;
            p.gof.seed = o.bootstrap_seed;
            p.xmax = length;
            dj["fit"] = ga::analyze_power_law(d, p);
            dj["fit"]["available"] = true;
        } catch (const std::exception& ex) {
            dj["fit"] = unavailable(ex.what());
        }
    } else {
        dj["fit"] =
            unavailable(fmt::format("{} pooled distances, fewer than {}", d.size(), o.min_tail));
    }
    json pooled;
    pooled["distances"] = dj;

    // Time spectra: the Welch PSDs of the seeds averaged ordinate by ordinate.
    json ts;
    std::vector<double> f, power;
    std::size_t n_psd = 0;
    double f_top_sum = 0.0;
    for (const auto& a : analyses) {
        if (!a.contains("time_spectrum") || !a["time_spectrum"].value("available", false)) continue;
        const auto fa = numbers(a["time_spectrum"]["psd"]["frequency_hz"]);
        const auto pa = numbers(a["time_spectrum"]["psd"]["power"]);
        if (n_psd == 0) {
            f = fa;
            power = pa;
        } else if (fa.size() == f.size() && pa.size() == power.size()) {
            for (std::size_t i = 0; i < power.size(); ++i) power[i] += pa[i];
        } else {
            continue;
        }
        f_top_sum += a["time_spectrum"].value("f_top_hz", 0.0);
        ++n_psd;
    }
    if (n_psd > 0 && f.size() >= 8) {
        for (double& p : power) p /= static_cast<double>(n_psd);
        ga::Psd psd;
        psd.frequency_hz = f;
        psd.power = power;
        psd.df_hz = f[1] - f[0];
        psd.segment_length = 2 * (f.size() - 1);
        ts["available"] = true;
        ts["seeds"] = n_psd;
        ts["psd"] = json{{"frequency_hz", f}, {"power", power}};
        // The straight part below the grain passage, as each seed fits it (analysis.md).
        ga::StraightRangeParams sp;
        sp.f_top_hz = f_top_sum / static_cast<double>(n_psd);
        try {
            const ga::SpectralSlope s = ga::fit_spectral_slope_straight(psd, sp);
            ts["slope"] = s;
            ts["vs_four_thirds"] = ga::compare_with_four_thirds(s);
        } catch (const InputError& ex) {
            ts["slope"] = unavailable(ex.what());
        }
    } else {
        ts = unavailable("no time spectra in the seeds' analyses");
    }
    pooled["time_spectrum"] = ts;
    e["pooled"] = pooled;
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

json run_ensemble(const EnsembleRequest& rq) {
    if (rq.jobs < 1) throw InputError("--jobs must be at least 1");
    check_ensemble_seeds(rq.first_seed, rq.seeds);
    fs::create_directories(rq.directory);
    std::vector<json> analyses(rq.seeds);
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
                r.directory = rq.directory / fmt::format("seed-{:04d}", seed);
                fs::create_directories(r.directory);
                r.quiet = true;
                r.figures = false;
                r.analysis = false;
                const RunOutcome out = execute_run(r);
                if (out.exit_code != 0) throw InputError(fmt::format("seed {} interrupted", seed));
                analyses[k] = write_run_analysis(r.directory, rq.per_seed);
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
    json e = pool_analyses(analyses, rq.pooled);
    e["directory"] = rq.directory.string();
    e["granpipe_version"] = GRANPIPE_VERSION;
    json config = config_record(rq.config);
    config.erase("scenario.seed");  // replaced in each run: the seeds are in "seeds"
    e["config"] = config;
    write_file_atomically(rq.directory / kEnsembleFile, e.dump(1) + "\n");
    if (rq.figures) pooled_figures(rq.directory, e);
    return e;
}

namespace {

/// Why a directory has no ensemble.json, from what it holds.
std::string missing_ensemble_reason(const fs::path& dir) {
    if (!fs::is_directory(dir)) return "no such file or directory";
    std::size_t seeds = 0, analysed = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
        if (!entry.is_directory() || !entry.path().filename().string().starts_with("seed-"))
            continue;
        ++seeds;
        if (fs::exists(entry.path() / run_files::kAnalysis)) ++analysed;
    }
    if (seeds > 0)
        return fmt::format(
            "it holds {} seed-<S>/ run directories, {} of them analysed: an ensemble writes "
            "{} only when every seed has run, so this one was stopped before the end (run it "
            "again)",
            seeds, analysed, kEnsembleFile);
    if (fs::exists(dir / run_files::kConfig))
        return "it is a run directory, not an ensemble (granpipe ensemble makes one)";
    return "and no seed-<S>/ run directories: not an ensemble directory";
}

}  // namespace

json read_ensemble(const fs::path& dir) {
    const fs::path file = fs::is_directory(dir) ? dir / kEnsembleFile : dir;
    std::ifstream in(file);
    if (!in)
        throw InputError(fmt::format("{}: no {}; {}", dir.string(), kEnsembleFile,
                                     missing_ensemble_reason(dir)));
    const json j = json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.contains("per_seed"))
        throw InputError(fmt::format("{}: not an ensemble.json", file.string()));
    return j;
}

namespace {

json side_summary(const json& e) {
    return json{{"scenario", e.value("scenario", std::string())},
                {"n_seeds", e.value("n_seeds", 0)},
                {"directory", e.value("directory", std::string())},
                {"granpipe_version",
                 e.contains("granpipe_version") ? e["granpipe_version"] : json(nullptr)}};
}

std::vector<std::uint64_t> seed_list(const json& e) {
    std::vector<std::uint64_t> seeds;
    if (e.contains("seeds") && e["seeds"].is_array())
        for (const auto& s : e["seeds"])
            if (s.is_number_unsigned()) seeds.push_back(s.get<std::uint64_t>());
    return seeds;
}

/// What differs between the two sides: every scenario key, the seeds, the versions, and
/// the observables that differ significantly (`measured`).
json differences_between(const json& a, const json& b, const json& measured) {
    json d;
    std::vector<std::string> unrecorded;
    if (!a.contains("config")) unrecorded.push_back("a");
    if (!b.contains("config")) unrecorded.push_back("b");
    if (unrecorded.empty()) {
        d["config"] = config_differences(a["config"], b["config"]);
    } else {
        d["config"] = nullptr;
        d["config_not_recorded_by"] = unrecorded;  // ensemble.json from an older granpipe
    }
    const auto sa = seed_list(a), sb = seed_list(b);
    std::vector<std::uint64_t> shared;
    for (const std::uint64_t s : sa)
        if (std::find(sb.begin(), sb.end(), s) != sb.end()) shared.push_back(s);
    d["seeds"] = json{{"a", sa}, {"b", sb}, {"shared", shared}, {"same", sa == sb}};
    const json va = side_summary(a)["granpipe_version"], vb = side_summary(b)["granpipe_version"];
    d["granpipe_version"] = json{{"a", va}, {"b", vb}, {"same", va == vb}};
    d["measured"] = measured;
    return d;
}

}  // namespace

json compare_ensembles(const json& a, const json& b, double significance) {
    json tests = json::object();
    std::size_t k = 0;
    for (const auto& [name, va] : a["per_seed"].items()) {
        if (!b["per_seed"].contains(name)) continue;
        const auto x = numbers(va), y = numbers(b["per_seed"][name]);
        if (x.size() < 2 || y.size() < 2) continue;
        double sx = 0, sy = 0;
        for (double v : x) sx += (v - x[0]) * (v - x[0]);
        for (double v : y) sy += (v - y[0]) * (v - y[0]);
        if (sx == 0 && sy == 0) continue;  // constant in both: no test
        json t = ga::welch_t_test(x, y);
        t["test"] = "welch_t";
        t["mean_a"] = ga::ensemble_summary(x).mean;
        t["mean_b"] = ga::ensemble_summary(y).mean;
        tests[name] = t;
        ++k;
    }
    const auto da = a.contains("pooled") ? numbers(a["pooled"]["distances"]["values_m"])
                                         : std::vector<double>{};
    const auto db = b.contains("pooled") ? numbers(b["pooled"]["distances"]["values_m"])
                                         : std::vector<double>{};
    if (da.size() >= 2 && db.size() >= 2) {
        json t = ga::ks_two_sample(da, db);
        t["test"] = "ks_two_sample";
        t["n_a"] = da.size();
        t["n_b"] = db.size();
        tests["distance_distribution"] = t;
        ++k;
    }
    const double per_test = k > 0 ? significance / static_cast<double>(k) : significance;
    json differing = json::array();
    for (auto& [name, t] : tests.items()) {
        t["different_bonferroni"] = t.value("p_value", 1.0) < per_test;
        if (t["different_bonferroni"].get<bool>()) differing.push_back(name);
    }
    json out;
    out["granpipe_version"] = GRANPIPE_VERSION;
    out["a"] = side_summary(a);
    out["b"] = side_summary(b);
    out["differences"] = differences_between(a, b, differing);
    out["tests"] = tests;
    out["n_tests"] = k;
    out["family_significance"] = significance;
    out["per_test_significance"] = per_test;
    out["differing"] = differing;
    out["different"] = !differing.empty();
    out["method"] =
        "Welch t on per-seed values, two-sample KS on pooled plug distances; Bonferroni: "
        "an observable differs if p < family_significance / n_tests";
    return out;
}

}  // namespace granpipe
