// The scenarios built into the binary, and resolving a scenario argument (a built-in
// name or a path to a TOML file) to a Config.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenario/config.hpp"

namespace granpipe {

struct BuiltinScenario {
    std::string name;
    std::string description;
    Config config;
};

/// poschel1992 (the C++ defaults: the paper's run) and poschel1992-gauss (Gaussian
/// radii, sigma = 0.1 R, docs/model.md). The same as scenarios/<name>.toml.
const std::vector<BuiltinScenario>& builtin_scenarios();

/// A built-in scenario by name, else the TOML file at that path (built-in names win).
/// Not validated: apply overrides first, then call validate(). Throws InputError for
/// an unknown name, listing the built-ins.
Config resolve_scenario(std::string_view name_or_path);

}  // namespace granpipe
