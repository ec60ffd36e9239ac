// `granpipe twin [NAME|FILE] [--epsilon E] [--grain ID] [--sample-every K] [--out DIR]
// [--fit-from T --fit-to T] [scenario options]`: the sensitivity test (run/twin.hpp).
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/number_flags.hpp"
#include "cli/run_directory.hpp"
#include "cli/scenario_options.hpp"
#include "core/error.hpp"
#include "run/signals.hpp"
#include "run/twin.hpp"

namespace granpipe::cli {

namespace fs = std::filesystem;

namespace {

struct TwinOptions {
    ScenarioOptions scenario;
    std::string out;
    TwinRequest request;
    bool no_figures = false, no_analysis = false;
};

int twin(TwinOptions& o) {
    TwinRequest rq = o.request;
    rq.config = resolve(o.scenario, true);
    if (rq.fit_t_hi_s < rq.fit_t_lo_s) throw InputError("--fit-to must be larger than --fit-from");
    rq.directory = create_run_directory(o.out, rq.config.scenario.name + "-twin");
    rq.figures = !o.no_figures;
    rq.analysis = !o.no_analysis;
    std::optional<TwinResult> result;
    try {
        result = run_twin(rq);
    } catch (const InputError&) {
        fs::remove_all(rq.directory);  // bad input found while building: leave nothing
        throw;
    }
    if (!result) {
        std::printf("granpipe twin: interrupted; no twin.json in %s/\n", rq.directory.c_str());
        return 128 + pending_stop_signal();
    }
    const TwinResult& j = *result;
    std::printf("granpipe twin: separation %.3g -> %.3g (max %.3g)\n", j.initial_separation,
                j.final_separation, j.max_separation);
    if (const DivergenceFit* d = j.divergence.get()) {
        std::printf(
            "granpipe twin: growth rate %.4g +- %.2g 1/s over t = %.4g..%.4g s (%.1f e-folds, "
            "%s)\n",
            d->rate_per_s, d->rate_error_per_s, d->t_lo_s, d->t_hi_s, d->e_folds,
            d->range_ok ? "range ok" : "range NOT ok");
    } else {
        std::printf("granpipe twin: no growth-rate fit: %s\n", j.divergence.reason().c_str());
    }
    if (j.energy.plateau_e_kin_z) {
        std::printf("granpipe twin: plateau e_kin differs by z = %.2f standard errors\n",
                    *j.energy.plateau_e_kin_z);
    }
    if (const DensityCorrelation* dc = j.density_correlation.get();
        dc && std::isfinite(dc->mean_last_fifth)) {
        std::printf("granpipe twin: density-field correlation over the last fifth %.3g\n",
                    dc->mean_last_fifth);
    }
    std::printf("granpipe twin: results in %s/ (twin.json, separation.csv, a/, b/, figures/)\n",
                rq.directory.c_str());
    return 0;
}

}  // namespace

void add_twin_command(CLI::App& app, Action& action) {
    auto opt = std::make_shared<TwinOptions>();
    auto* cmd = app.add_subcommand(
        "twin", "Run a scenario twice, the second with one grain moved by epsilon R");
    add_scenario_options(*cmd, opt->scenario);
    cmd->add_option("--epsilon", opt->request.epsilon, "displacement of the grain, in units of R")
        ->capture_default_str()
        ->check(real_in(0.0, 1.0, Ends::OpenLow));
    cmd->add_option("--grain", opt->request.grain, "id of the displaced grain")
        ->capture_default_str()
        ->check(integer_in(0, INT32_MAX));
    cmd->add_option("--sample-every", opt->request.sample_every, "steps between separation samples")
        ->capture_default_str()
        ->check(integer_in(1, 1000000000));
    cmd->add_option("--fit-from", opt->request.fit_t_lo_s,
                    "start of the growth-rate fit (s; default: automatic)")
        ->check(non_negative_real());
    cmd->add_option("--fit-to", opt->request.fit_t_hi_s, "end of the growth-rate fit (s)")
        ->check(non_negative_real());
    cmd->add_option("--out", opt->out,
                    "output directory (default: runs/<scenario>-twin-<UTC time>)");
    cmd->add_flag("--quiet,-q", opt->request.quiet, "no progress output");
    cmd->add_flag("--no-figures", opt->no_figures, "do not draw figures");
    cmd->add_flag("--no-analysis", opt->no_analysis, "do not analyse the two runs");
    cmd->callback([&action, opt] { action = [opt] { return twin(*opt); }; });
}

}  // namespace granpipe::cli
