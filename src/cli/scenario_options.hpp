// The options shared by every command that takes a scenario: NAME|FILE, --set, --seed,
// --steps. resolve() applies them in that order and validates the result.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "scenario/config.hpp"

namespace granpipe::cli {

struct ScenarioOptions {
    std::string scenario = "poschel1992";
    std::vector<std::string> overrides;
    std::optional<std::uint64_t> seed;
    std::optional<std::int64_t> steps;
};

void add_scenario_options(CLI::App& command, ScenarioOptions& options);

/// Built-in or file, then --set, --seed, --steps; validated. Warnings go to stderr.
Config resolve(const ScenarioOptions& options, bool print_warnings = false);

}  // namespace granpipe::cli
