#include "cli/scenario_options.hpp"

#include <fmt/format.h>

#include <cstdio>

#include "cli/number_flags.hpp"
#include "scenario/builtin_scenarios.hpp"
#include "scenario/config_loader.hpp"
#include "scenario/config_validate.hpp"

namespace granpipe::cli {

void add_scenario_options(CLI::App& command, ScenarioOptions& o) {
    command
        .add_option("scenario", o.scenario,
                    "built-in scenario name (see `granpipe scenarios`) or TOML file")
        ->capture_default_str();
    command.add_option("--set", o.overrides, "override one key, e.g. --set grains.count=300")
        ->type_name("KEY=VALUE");
    command.add_option("--seed", o.seed, "random seed (scenario.seed)")->check(seed_number());
    command.add_option("--steps", o.steps, "total number of time steps (scenario.steps)")
        ->check(step_count());
}

Config resolve(const ScenarioOptions& o, bool print_warnings) {
    Config c = resolve_scenario(o.scenario);
    for (const std::string& assignment : o.overrides) apply_override(c, assignment);
    // Already read in full and range-checked by their validators (cli/number_flags.hpp).
    if (o.seed) {
        c.scenario.seed = *o.seed;
        c.sources.keys["scenario.seed"] = fmt::format("--seed {}", *o.seed);
    }
    if (o.steps) {
        c.scenario.steps = *o.steps;
        c.sources.keys["scenario.steps"] = fmt::format("--steps {}", *o.steps);
    }
    validate(c);
    if (print_warnings) {
        for (const std::string& w : collect_warnings(c)) {
            std::fprintf(stderr, "granpipe: warning: %s\n", w.c_str());
        }
    }
    return c;
}

}  // namespace granpipe::cli
