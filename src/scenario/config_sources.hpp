// Provenance of a Config's values: for each dotted key ("grains.count") where its
// value came from ("scen.toml:7", "--set grains.count=300"), so that validate() can
// name the file and line of an offending key long after loading.
#pragma once

#include <map>
#include <string>
#include <string_view>

namespace granpipe {

struct ConfigSources {
    /// Origin of every key not listed in `keys`: the built-in scenario or the file
    /// whose defaults were kept (e.g. "built-in scenario 'poschel1992'", "scen.toml").
    std::string base = "built-in defaults";
    /// Dotted key -> origin of its value, e.g. "grains.count" -> "scen.toml:7".
    std::map<std::string, std::string, std::less<>> keys;

    /// Origin of `key`: its own entry, else `base`.
    const std::string& origin(std::string_view key) const {
        const auto it = keys.find(key);
        return it == keys.end() ? base : it->second;
    }
};

}  // namespace granpipe
