// `granpipe plot DIR [--format png|svg|pdf] [--movie]`: (re)draws a run's figures.
#include <cstdio>
#include <memory>

#include "cli/commands.hpp"
#include "cli/run_directory.hpp"
#include "run/figures.hpp"
#include "run/run_files.hpp"

namespace granpipe::cli {

void add_plot_command(CLI::App& app, Action& action) {
    struct Options {
        std::string dir;
        FigureRequest request;
    };
    auto opt = std::make_shared<Options>();
    auto* cmd = app.add_subcommand("plot", "Draw the figures of a run directory");
    cmd->add_option("dir", opt->dir, "run directory")->required();
    cmd->add_option("--format", opt->request.format, "png, svg or pdf")
        ->check(CLI::IsMember({"png", "svg", "pdf"}))
        ->capture_default_str();
    cmd->add_flag("--movie", opt->request.movie, "also make figures/flow.mp4 from the snapshots");
    cmd->callback([&action, opt] {
        action = [opt] {
            require_run_files(opt->dir, "plot",
                              {run_files::kConfig, run_files::kEnergies, run_files::kDensity});
            for (const auto& f : make_figures(opt->dir, opt->request))
                std::printf("%s\n", f.c_str());
            return 0;
        };
    });
}

}  // namespace granpipe::cli
