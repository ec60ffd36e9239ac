// `granpipe ensemble [NAME|FILE] --seeds N --jobs J [--first-seed S | --seed S] [--out DIR]` and
// `granpipe compare A B`: A and B are ensemble directories (with ensemble.json) or
// scenarios, which are then run as ensembles first (run/ensemble.hpp).
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <memory>

#include "cli/commands.hpp"
#include "cli/number_flags.hpp"
#include "cli/run_directory.hpp"
#include "cli/scenario_options.hpp"
#include "core/error.hpp"
#include "run/ensemble.hpp"
#include "run/result_file.hpp"

namespace granpipe::cli {

namespace fs = std::filesystem;

namespace {

struct EnsembleOptions {
    ScenarioOptions scenario;
    std::string out;
    std::size_t seeds = 16;
    std::uint64_t first_seed = 1;
    std::size_t jobs = 2;
    std::size_t seed_bootstrap = 200;
    std::size_t bootstrap = 1000;
    bool quiet = false;
    bool no_figures = false;
};

EnsembleRequest request_for(const EnsembleOptions& o, const ScenarioOptions& s,
                            const fs::path& dir) {
    EnsembleRequest rq;
    rq.config = resolve(s, !o.quiet);
    rq.directory = dir;
    rq.seeds = o.seeds;
    rq.first_seed = o.first_seed;
    rq.jobs = o.jobs;
    rq.per_seed.n_bootstrap = o.seed_bootstrap;
    rq.pooled.n_bootstrap = o.bootstrap;
    rq.quiet = o.quiet;
    rq.figures = !o.no_figures;
    return rq;
}

void print_ensemble(const EnsembleResult& e) {
    auto line = [&](const char* name, const char* unit) {
        const auto it = e.summary.observables.find(name);
        if (it == e.summary.observables.end() || !it->second.standard_error) return;
        std::printf("  %-36s %.5g +- %.2g %s (n = %zu)\n", name, it->second.mean,
                    *it->second.standard_error, unit, it->second.n);
    };
    std::printf("granpipe ensemble: %s, %zu seeds\n", e.scenario.c_str(), e.n_seeds);
    line("departure_step", "steps");
    line("peak_step", "steps");
    line("plateau_e_kin_J", "J");
    line("plateau_rot_over_kin", "");
    line("plugs_per_sample", "");
    line("plug_velocity_m_s", "m/s");
    line("com_velocity_m_s", "m/s");
    line("time_spectrum_alpha", "");
    const DistanceSet& d = e.pooled.distances;
    if (const analysis::PowerLawAnalysis* f = d.fit.get()) {
        std::printf("  pooled distances: n = %zu, alpha %.3g +- %.2g, bootstrap p %.3g: %s\n", d.n,
                    f->power_law.alpha, f->power_law.alpha_error, f->goodness_of_fit.p_value,
                    f->verdict.c_str());
    }
    const PooledSpectrum* t = e.pooled.time_spectrum.get();
    if (const analysis::SpectralSlope* s = t ? t->slope.get() : nullptr) {
        std::printf("  pooled time spectrum: alpha %.3g +- %.2g over %.3g-%.3g Hz\n", s->alpha,
                    s->alpha_error, s->f_lo_hz, s->f_hi_hz);
    }
}

int ensemble(const EnsembleOptions& o) {
    const Config c = resolve(o.scenario, false);
    check_ensemble_seeds(o.first_seed, o.seeds);  // before a directory is made
    const fs::path dir = create_run_directory(o.out, c.scenario.name + "-ensemble");
    const EnsembleResult e = run_ensemble(request_for(o, o.scenario, dir));
    print_ensemble(e);
    std::printf("granpipe ensemble: results in %s/ensemble.json\n", dir.c_str());
    return 0;
}

struct CompareOptions {
    EnsembleOptions ensemble;
    std::string a, b;
    double significance = 0.05;
};

EnsembleResult load_or_run(const CompareOptions& o, const std::string& what, const fs::path& base,
                           const char* tag) {
    if (fs::is_directory(what) || (fs::exists(what) && fs::path(what).extension() == ".json"))
        return read_ensemble(what);
    ScenarioOptions s = o.ensemble.scenario;
    s.scenario = what;
    const fs::path dir = base / fmt::format("{}-{}", tag, fs::path(what).stem().string());
    fs::create_directories(dir);
    return run_ensemble(request_for(o.ensemble, s, dir));
}

/// compare's status when the two sides differ significantly, as diff's when files differ.
/// (An internal error is 1 too and says "internal error"; bad input stays 2, the
/// environment 3: core/error.hpp.)
constexpr int kCompareDifferent = 1;

bool exists_as_ensemble(const std::string& what) {
    return fs::is_directory(what) || fs::exists(what);
}

int compare(const CompareOptions& o) {
    const bool run_any = !exists_as_ensemble(o.a) || !exists_as_ensemble(o.b);
    if (run_any) check_ensemble_seeds(o.ensemble.first_seed, o.ensemble.seeds);
    fs::path base;
    // compare.json goes where the scenarios run, or to --out; otherwise only to stdout.
    if (run_any || !o.ensemble.out.empty()) base = create_run_directory(o.ensemble.out, "compare");
    const EnsembleResult a = load_or_run(o, o.a, base, "a");
    const EnsembleResult b = load_or_run(o, o.b, base, "b");
    ComparisonResult r = compare_ensembles(a, b, o.significance);
    const bool different = r.different;
    r.exit_status = different ? kCompareDifferent : 0;
    const nlohmann::json document = r;
    if (!base.empty()) write_result_file(base / "compare.json", document, 2);
    std::printf("%s\n", document.dump(2).c_str());
    const nlohmann::json& config = r.differences.config;
    const std::string keys = config.is_null()
                                 ? std::string("scenario keys not recorded on both sides")
                                 : fmt::format("{} scenario keys differ", config.size());
    std::fprintf(stderr, "granpipe compare: %s vs %s: %s; %s\n", o.a.c_str(), o.b.c_str(),
                 different ? "significantly different" : "no significant difference", keys.c_str());
    return different ? kCompareDifferent : 0;
}

void add_shared(CLI::App& cmd, EnsembleOptions& o) {
    cmd.add_option("--seeds", o.seeds, "number of seeds")
        ->capture_default_str()
        ->check(integer_in(1, 100000));
    // One option, two names: an ensemble has no single seed, and `--seed S` (the name
    // every other command uses) means the same first seed.
    cmd.add_option("--first-seed,--seed", o.first_seed,
                   "first seed: the runs use seeds S, S+1, ..., S+N-1 (N = --seeds)")
        ->capture_default_str()
        ->check(seed_number());
    cmd.add_option("--jobs,-j", o.jobs, "runs in parallel")
        ->capture_default_str()
        ->check(integer_in(1, 1024));
    cmd.add_option("--seed-bootstrap", o.seed_bootstrap, "bootstrap replicates per seed")
        ->capture_default_str()
        ->check(integer_in(1, 1000000));
    cmd.add_option("--bootstrap", o.bootstrap, "bootstrap replicates of the pooled fit")
        ->capture_default_str()
        ->check(integer_in(1, 1000000));
    cmd.add_flag("--quiet,-q", o.quiet, "no progress output");
    cmd.add_flag("--no-figures", o.no_figures, "no pooled figures");
}

}  // namespace

void add_ensemble_commands(CLI::App& app, Action& action) {
    auto opt = std::make_shared<EnsembleOptions>();
    auto* cmd = app.add_subcommand("ensemble",
                                   "Run independent seeds in parallel and pool their statistics");
    add_scenario_options(*cmd, opt->scenario);
    // The scenario's --seed would set scenario.seed, which each run replaces: the name
    // belongs to the first seed here (add_shared).
    if (CLI::Option* seed = cmd->get_option_no_throw("--seed")) cmd->remove_option(seed);
    cmd->add_option("--out", opt->out,
                    "output directory (default: runs/<scenario>-ensemble-<UTC time>)");
    add_shared(*cmd, *opt);
    cmd->callback([&action, opt] { action = [opt] { return ensemble(*opt); }; });

    auto copt = std::make_shared<CompareOptions>();
    auto* cmp = app.add_subcommand(
        "compare", "Do two scenarios (or ensemble directories) differ significantly?");
    cmp->add_option("a", copt->a, "ensemble directory, ensemble.json, or scenario")->required();
    cmp->add_option("b", copt->b, "ensemble directory, ensemble.json, or scenario")->required();
    cmp->add_option("--set", copt->ensemble.scenario.overrides,
                    "override for scenarios that are run")
        ->type_name("KEY=VALUE");
    cmp->add_option("--steps", copt->ensemble.scenario.steps, "steps for scenarios that are run")
        ->check(step_count());
    cmp->add_option("--out", copt->ensemble.out,
                    "where scenarios are run (default: runs/compare-<UTC time>)");
    cmp->add_option("--significance", copt->significance, "family-wise significance (Bonferroni)")
        ->capture_default_str()
        ->check(real_in(0.0, 1.0, Ends::Open));
    add_shared(*cmp, copt->ensemble);
    cmp->footer(
        "Exit status (as diff's): 0 no observable differs significantly, 1 at least one "
        "does, 2 bad input, 3 the environment (a file that cannot be read or written). "
        "compare.json (in --out, or where the scenarios ran; always on stdout) lists the "
        "tests and what differs: scenario keys, seeds, versions, measured observables.");
    cmp->callback([&action, copt] { action = [copt] { return compare(*copt); }; });
}

}  // namespace granpipe::cli
