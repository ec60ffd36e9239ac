// granpipe: the command-line entry point. Exit status: 0 success, 2 bad input (one
// message naming the problem), 1 an internal error, 128 + signal when interrupted.
#include <cstdio>
#include <exception>

#include "cli/commands.hpp"
#include "core/error.hpp"

int main(int argc, char** argv) {
    using namespace granpipe;
    CLI::App app{"granpipe: granular flow through narrow pipes (2D DEM, Poschel 1992 and beyond)",
                 "granpipe"};
    app.set_version_flag("--version", std::string("granpipe ") + GRANPIPE_VERSION);
    app.require_subcommand(1);
    cli::Action action;
    cli::add_run_command(app, action);
    cli::add_scenario_commands(app, action);
    cli::add_plot_command(app, action);
    cli::add_analyze_command(app, action);
    cli::add_stats_command(app, action);
    cli::add_twin_command(app, action);
    cli::add_ensemble_commands(app, action);
    cli::add_bench_command(app, action);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "granpipe: error: %s (see granpipe --help)\n", e.what());
        return kExitBadInput;
    }
    try {
        return action ? action() : 0;
    } catch (const InputError& e) {
        std::fprintf(stderr, "granpipe: error: %s\n", e.what());
        return kExitBadInput;
    } catch (const EnvironmentError& e) {
        std::fprintf(stderr, "granpipe: error: %s\n", e.what());
        return kExitEnvironment;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "granpipe: internal error: %s\n", e.what());
        return 1;
    }
}
