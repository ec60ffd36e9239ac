// Reading a scenario: a TOML file (or string) overlaid on the default Config, and the
// command line's `--set table.key=value` overrides. Loading checks syntax, key names,
// types and enum spellings; ranges are checked by validate() (config_validate.hpp),
// which still knows each key's file and line through Config::sources.
#pragma once

#include <filesystem>
#include <string_view>

#include "scenario/config.hpp"

namespace granpipe {

/// Loads a scenario file: the C++ defaults (the paper's run), overlaid with the file's
/// keys. Relative `grains.initial_state` paths are resolved against the file's
/// directory (and stored absolute). Throws InputError naming the file and line.
Config load_config_file(const std::filesystem::path& path);

/// As load_config_file, from text; `source_name` names it in messages. Relative
/// paths are resolved against `base_dir`, or kept as written if it is empty.
Config load_config_string(std::string_view toml, std::string_view source_name,
                          const std::filesystem::path& base_dir = {});

/// Applies one `table.key=value` assignment (the CLI's --set). The value is read as a
/// TOML value (`300`, `1e-5`, `true`, `"gaussian"`); for string keys a bare word is
/// taken as the string. Relative paths are resolved against the working directory.
/// Throws InputError "--set <assignment>: ...".
void apply_override(Config& config, std::string_view assignment);

}  // namespace granpipe
