// `granpipe scenarios` lists the built-in scenarios; `granpipe config NAME|FILE`
// prints the complete resolved scenario as TOML, ready to save, edit and run.
#include <cstdio>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "cli/scenario_options.hpp"
#include "scenario/builtin_scenarios.hpp"
#include "scenario/config_writer.hpp"

namespace granpipe::cli {

void add_scenario_commands(CLI::App& app, Action& action) {
    auto* list = app.add_subcommand("scenarios", "List the built-in scenarios");
    list->callback([&action] {
        action = [] {
            for (const auto& b : builtin_scenarios()) {
                std::printf("%-20s %s\n", b.name.c_str(), b.description.c_str());
            }
            return 0;
        };
    });

    auto* config = app.add_subcommand("config", "Print the complete resolved scenario as TOML");
    auto options = std::make_shared<ScenarioOptions>();
    add_scenario_options(*config, *options);
    config->callback([&action, options] {
        action = [options] {
            const Config c = resolve(*options);
            std::fputs(to_toml(c).c_str(), stdout);
            return 0;
        };
    });
}

}  // namespace granpipe::cli
