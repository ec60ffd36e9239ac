// granpipe: the command-line entry point. Every error is one line on stderr and one exit
// status, as listed in core/error.hpp (README.md, "Exit status"): 0 success, 1 an
// internal error, 2 bad input, 3 the environment (a path that cannot be created, written
// or read), 4 a blow-up, 128 + signal when interrupted.
#include <cstdio>
#include <exception>
#include <filesystem>
#include <string>
#include <system_error>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "run/build_info.hpp"
#include "run/provenance.hpp"

namespace {

/// A file-system error as "what failed [paths]: cause", without the library's prefix.
std::string describe(const std::filesystem::filesystem_error& e) {
    std::string what = e.what();
    const std::string prefix = "filesystem error: ";
    if (what.starts_with(prefix)) what.erase(0, prefix.size());
    return what;
}

int report(const char* kind, const std::string& message, int status) {
    std::fprintf(stderr, "granpipe: %s: %s\n", kind, message.c_str());
    return status;
}

}  // namespace

int main(int argc, char** argv) {
    using namespace granpipe;
    record_command_line(argc, argv);
    CLI::App app{"granpipe: granular flow through narrow pipes (2D DEM, Poschel 1992 and beyond)",
                 "granpipe"};
    app.set_version_flag("--version", version_text(build_info()));
    app.require_subcommand(1);
    cli::Action action;
    cli::add_run_command(app, action);
    cli::add_scenario_commands(app, action);
    cli::add_plot_command(app, action);
    cli::add_analyze_command(app, action);
    cli::add_stats_command(app, action);
    cli::add_twin_command(app, action);
    cli::add_ensemble_commands(app, action);
    cli::add_sweep_command(app, action);
    cli::add_bench_command(app, action);
    cli::add_completion_command(app, action);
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
        return report("error", e.what(), kExitBadInput);
    } catch (const EnvironmentError& e) {
        return report("error", e.what(), kExitEnvironment);
    } catch (const BlowUpError& e) {
        return report("blow-up", e.what(), kExitBlowUp);
    } catch (const std::filesystem::filesystem_error& e) {
        // A directory that cannot be created or listed, a name too long, ...: the machine's
        // answer, wherever in the program it came from.
        return report("error", describe(e), kExitEnvironment);
    } catch (const std::system_error& e) {
        // Write, fsync or rename failures of the I/O layers (a full disk, a read-only file
        // system), and threads the system would not start.
        return report("error", e.what(), kExitEnvironment);
    } catch (const std::exception& e) {
        return report("internal error", e.what(), kExitInternal);
    }
}
