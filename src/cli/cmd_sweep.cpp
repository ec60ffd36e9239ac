// `granpipe sweep [NAME|FILE] --vary KEY=V1,V2,... [--vary KEY=lo:hi:n[:log]] --seeds N
// --out DIR [--jobs J] [--steps S]`: a grid of config keys times seeds (run/sweep.hpp,
// docs/sweeps.md). A scenario file's [sweep] table gives the grid and seeds when the
// command line does not. Under mpirun (a build with MPI) the members are spread over the
// ranks (run/sweep_ranks.hpp) and rank 0 writes the tables once all are done.
#include <fmt/format.h>

#include <cstdint>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/number_flags.hpp"
#include "cli/scenario_options.hpp"
#include "core/error.hpp"
#include "run/figures.hpp"
#include "run/report_html.hpp"
#include "run/signals.hpp"
#include "run/sweep.hpp"
#include "run/sweep_collect.hpp"
#include "run/sweep_figures.hpp"
#include "run/sweep_ranks.hpp"
#include "scenario/sweep_grid.hpp"
#include "scenario/sweep_presets.hpp"

namespace granpipe::cli {

namespace fs = std::filesystem;

namespace {

struct SweepOptions {
    ScenarioOptions scenario;
    std::vector<std::string> vary;
    std::string preset;
    std::optional<std::size_t> seeds;
    std::optional<std::uint64_t> first_seed;
    std::optional<std::size_t> bootstrap;
    std::string out;
    std::size_t jobs = 1;
    bool quiet = false;
    bool no_figures = false;
};

/// The grid and the settings: the command line's where given, else the file's [sweep].
SweepPlan plan_of(const SweepOptions& o, bool print_warnings) {
    const Config base = resolve(o.scenario, print_warnings);
    const std::optional<SweepFileTable> file = read_sweep_table(o.scenario.scenario);
    std::vector<SweepAxis> axes;
    std::size_t default_seeds = file && file->seeds ? *file->seeds : 1;
    if (!o.preset.empty()) {
        const SweepPreset& preset = sweep_preset(o.preset);
        for (const std::string& spec : preset.vary)
            axes.push_back(parse_vary(spec, fmt::format("--preset {} ({})", preset.name, spec)));
        default_seeds = preset.seeds;
    } else if (!o.vary.empty()) {
        for (const std::string& spec : o.vary) axes.push_back(parse_vary(spec, "--vary " + spec));
    } else if (file) {
        axes = file->axes;
    }
    granpipe::SweepSettings settings;
    settings.seeds = o.seeds.value_or(default_seeds);
    settings.first_seed = o.first_seed.value_or(file && file->first_seed ? *file->first_seed : 1);
    settings.bootstrap = o.bootstrap.value_or(file && file->bootstrap ? *file->bootstrap : 200);
    constexpr auto kLargest = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max());
    if (settings.first_seed > kLargest || settings.seeds - 1 > kLargest - settings.first_seed)
        throw InputError(fmt::format(
            "--first-seed {} with --seeds {}: a sweep's seeds must lie in 0 .. 2^63 - 1",
            settings.first_seed, settings.seeds));
    return make_sweep_plan(o.out, base, SweepGrid(std::move(axes)), settings);
}

void print_regimes(const std::vector<SweepRow>& rows) {
    std::map<std::string, std::size_t> count;
    std::size_t borderline = 0;
    for (const SweepRow& r : rows) {
        ++count[r.regime];
        if (r.margin && *r.margin < 0.1) ++borderline;
    }
    std::string text;
    for (const auto& [regime, n] : count)
        text += fmt::format("{}{} {}", text.empty() ? "" : ", ", n, regime);
    std::printf("granpipe sweep: %zu members: %s; %zu with a margin below 0.1\n", rows.size(),
                text.c_str(), borderline);
}

/// Rank 0 makes the directory this sweep's; every rank learns whether it could. The
/// status is the exit status of the error (core/error.hpp), 0 when claimed.
void claim_on_rank0(const SweepPlan& plan, const SweepRanks& ranks) {
    int status = 0;
    if (ranks.rank() == 0) {
        try {
            claim_sweep_directory(plan);
        } catch (const InputError&) {
            ranks.from_rank0(kExitBadInput);
            throw;
        } catch (const std::exception&) {
            ranks.from_rank0(kExitEnvironment);
            throw;
        }
    }
    status = ranks.from_rank0(status);
    if (status == kExitBadInput)
        throw InputError(
            fmt::format("rank 0 refused {} (its message above)", plan.directory.string()));
    if (status != 0)
        throw EnvironmentError(fmt::format("rank 0 could not prepare {} (its message above)",
                                           plan.directory.string()));
}

int sweep(const SweepOptions& o) {
    install_stop_handlers();
    const SweepRanks ranks;
    const bool speaks = ranks.rank() == 0;
    const SweepPlan plan = plan_of(o, speaks && !o.quiet);  // every member validated first
    claim_on_rank0(plan, ranks);
    granpipe::SweepOptions run;
    run.jobs = o.jobs;
    run.quiet = o.quiet;
    run.analysis.n_bootstrap = plan.settings.bootstrap;
    run.rank = ranks.rank();
    run.ranks = ranks.size();
    const SweepProgress p = run_sweep_members(plan, run);
    // Every rank's members are done (or stopped) before rank 0 reads their directories.
    const int exit_code = ranks.largest(p.exit_code);
    if (exit_code != 0) {
        if (speaks)
            std::fprintf(stderr,
                         "granpipe sweep: interrupted; the same command again finishes it (%s)\n",
                         plan.directory.c_str());
        return exit_code;
    }
    if (!speaks) return 0;
    const std::vector<SweepRow> rows = collect_sweep(plan);
    if (!o.quiet) print_regimes(rows);
    if (!o.no_figures && figures_built()) {
        try {
            draw_sweep_figures(plan, rows);
        } catch (const std::exception& e) {  // the tables are written: figures are extra
            std::fprintf(stderr, "granpipe: warning: sweep figures: %s\n", e.what());
        }
    }
    try {  // last, from the tables and figures just written (docs/report.md)
        write_report(plan.directory, ReportKind::Sweep);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granpipe: warning: index.html: %s\n", e.what());
    }
    const std::string where =
        ranks.size() > 1 ? fmt::format(" on rank 0 of {}", ranks.size()) : std::string();
    std::printf(
        "granpipe sweep: %zu members%s (%zu run, %zu resumed, %zu analysed, %zu done "
        "before); results in %s/sweep.csv, sweep.json and index.html\n",
        p.mine, where.c_str(), p.ran, p.resumed, p.analysed, p.done_before, plan.directory.c_str());
    return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app, Action& action) {
    auto opt = std::make_shared<SweepOptions>();
    auto* cmd = app.add_subcommand(
        "sweep", "Run a grid of config keys times seeds, classify each run's regime, tabulate");
    add_scenario_options(*cmd, opt->scenario);
    // Each member's seed comes from --seeds and --first-seed (as in `granpipe ensemble`).
    if (CLI::Option* seed = cmd->get_option_no_throw("--seed")) cmd->remove_option(seed);
    cmd->add_option("--vary", opt->vary,
                    "a varied key: KEY=V1,V2,... or KEY=lo:hi:n or KEY=lo:hi:n:log (repeatable; "
                    "replaces the scenario file's [sweep] vary)")
        ->type_name("KEY=VALUES");
    std::string presets;
    for (const SweepPreset& p : sweep_presets())
        presets += fmt::format("{}{}: {}", presets.empty() ? "" : "; ", p.name, p.description);
    cmd->add_option("--preset", opt->preset, "a built-in grid: " + presets)->excludes("--vary");
    cmd->add_option("--seeds", opt->seeds, "seeds per grid point (default: [sweep] seeds, or 1)")
        ->check(integer_in(1, static_cast<std::int64_t>(kMaxSweepMembers)));
    cmd->add_option("--first-seed", opt->first_seed,
                    "first seed: S, S+1, ..., S+N-1 (default: [sweep] first_seed, or 1)")
        ->check(seed_number());
    cmd->add_option("--bootstrap", opt->bootstrap,
                    "bootstrap replicates of each member's power-law fit (default 200)")
        ->check(integer_in(1, 1000000));
    cmd->add_option("--out", opt->out, "the sweep's directory (rerun into it to resume)")
        ->required();
    cmd->add_option("--jobs,-j", opt->jobs, "members run at a time")
        ->capture_default_str()
        ->check(integer_in(1, 1024));
    cmd->add_flag("--quiet,-q", opt->quiet, "no progress output");
    cmd->add_flag("--no-figures", opt->no_figures,
                  "no figures in DIR/figures (regime map, fundamental diagram, measures)");
    cmd->footer(
        "Every member is a run directory DIR/<key=value,...>,seed=<S>; DIR/sweep.toml holds "
        "the sweep's definition, DIR/sweep.csv one row per member, DIR/sweep.json the mean and "
        "standard error per grid point (docs/sweeps.md). Interrupted (SIGINT, SIGTERM, a "
        "kill), the same command again finishes only what is missing.");
    cmd->callback([&action, opt] { action = [opt] { return sweep(*opt); }; });
}

}  // namespace granpipe::cli
