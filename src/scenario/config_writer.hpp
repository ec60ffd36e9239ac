// Config -> TOML text: the complete resolved scenario, every key, one comment each.
// load_config_string(to_toml(c), ...) == c exactly (doubles in shortest round-trip form).
#pragma once

#include <string>

#include "scenario/config.hpp"

namespace granpipe {

/// The scenario as a TOML document, written for humans and for exact reloading.
std::string to_toml(const Config& config);

/// A double as a TOML float that reads back to the same bits ("1e-05", "600.0", "inf").
std::string toml_float(double value);

/// A string as a TOML basic string, quotes and escapes included.
std::string toml_string(std::string_view text);

}  // namespace granpipe
