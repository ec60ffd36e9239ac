// The built-in scenarios: the paper's run and its Gaussian-radii twin.
#include "scenario/builtin_scenarios.hpp"

#include <fmt/format.h>

#include <filesystem>

#include "core/error.hpp"
#include "scenario/config_loader.hpp"

namespace granpipe {
namespace {

BuiltinScenario make(Config config) {
    config.sources.base = fmt::format("built-in scenario '{}'", config.scenario.name);
    return {config.scenario.name, config.scenario.description, std::move(config)};
}

std::vector<BuiltinScenario> make_builtins() {
    std::vector<BuiltinScenario> list;
    list.push_back(make(Config{}));

    Config gauss;
    gauss.scenario.name = "poschel1992-gauss";
    gauss.scenario.description =
        "Poschel (1992) with Gaussian radii: sigma = 0.1 R, truncated at 3 sigma";
    gauss.grains.distribution = RadiusDistribution::Gaussian;
    gauss.grains.radius_sigma_rel = 0.1;
    list.push_back(make(gauss));
    return list;
}

}  // namespace

const std::vector<BuiltinScenario>& builtin_scenarios() {
    static const std::vector<BuiltinScenario> list = make_builtins();
    return list;
}

Config resolve_scenario(std::string_view name_or_path) {
    for (const auto& builtin : builtin_scenarios())
        if (builtin.name == name_or_path) return builtin.config;
    const std::filesystem::path path(name_or_path);
    std::error_code ec;
    if (std::filesystem::exists(path, ec)) return load_config_file(path);
    std::string names;
    for (const auto& builtin : builtin_scenarios())
        names += fmt::format("{}{}", names.empty() ? "" : ", ", builtin.name);
    throw InputError(
        fmt::format("unknown scenario '{}': neither a built-in scenario ({}) nor an existing file",
                    name_or_path, names));
}

}  // namespace granpipe
