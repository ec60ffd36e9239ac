// The subcommands of `granpipe`. Each adds itself to the CLI11 app and sets the
// function that runs it; main.cpp only dispatches and maps errors to exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace granpipe::cli {

/// What a parsed subcommand runs; returns the process exit code.
using Action = std::function<int()>;

void add_run_command(CLI::App& app, Action& action);
void add_scenario_commands(CLI::App& app, Action& action);  // scenarios, config
void add_plot_command(CLI::App& app, Action& action);
void add_analyze_command(CLI::App& app, Action& action);
void add_stats_command(CLI::App& app, Action& action);  // stats powerlaw
void add_twin_command(CLI::App& app, Action& action);
void add_ensemble_commands(CLI::App& app, Action& action);  // ensemble, compare
void add_sweep_command(CLI::App& app, Action& action);
void add_bench_command(CLI::App& app, Action& action);
void add_completion_command(CLI::App& app, Action& action);  // bash completion script

}  // namespace granpipe::cli
