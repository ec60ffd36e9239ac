// `granpipe bench [--quick] [--sizes N,...] [--steps N] [--threads T,...] [--rounds N]
// [--block-steps N] [--no-paper] [--no-history-law]`: the standard speed benchmark
// (docs/performance.md): steps/s, grain-steps/s, ns per grain-step, peak memory and threads, for
// the paper's system and longer pipes.
#include <iostream>
#include <memory>

#include "bench/bench_suite.hpp"
#include "cli/commands.hpp"
#include "cli/number_flags.hpp"

namespace granpipe::cli {

void add_bench_command(CLI::App& app, Action& action) {
    auto opt = std::make_shared<BenchOptions>();
    auto* cmd = app.add_subcommand("bench", "Time the standard systems (docs/performance.md)");
    cmd->add_flag("--quick", opt->quick, "sizes up to 6e4 grains, fewer steps (seconds)");
    cmd->add_option("--sizes", opt->sizes, "grain counts of the longer pipes (multiples of 600)")
        ->delimiter(',')
        ->check(integer_in(600, 600000000));
    cmd->add_option("--steps", opt->steps, "timed steps per window (0: automatic)")
        ->check(integer_in(0, 1000000000));
    cmd->add_option("--threads", opt->threads, "OpenMP thread counts, one row each")
        ->delimiter(',')
        ->check(integer_in(1, 256));
    cmd->add_option("--rounds", opt->rounds,
                    "interleaved rounds per system (one window per thread count each); "
                    "medians and ranges over the rounds")
        ->check(integer_in(1, 1000));
    cmd->add_option("--block-steps", opt->block_steps,
                    "most steps of a wavefront block (1: none; 0: the default, "
                    "engine/simulation.hpp); never changes the results")
        ->check(integer_in(0, 64));
    cmd->add_flag("!--no-paper", opt->paper_row, "skip the paper's 600-grain system");
    cmd->add_flag("!--no-history-law", opt->history_law,
                  "skip the \"-h\" rows (each system again with a contact law that keeps "
                  "history)");
    cmd->callback([&action, opt] {
        action = [opt] {
            run_bench_suite(*opt, std::cout);
            return 0;
        };
    });
}

}  // namespace granpipe::cli
