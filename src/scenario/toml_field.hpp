// Internal to the scenario layer: assigning one parsed TOML value to one Config field,
// with the type checks and the one-line error messages shared by the file loader and
// the --set overrides.
#pragma once

#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/config.hpp"

namespace granpipe::detail {

/// Sets the field `table.key` of `config` from `node`. Returns false if there is no
/// such key. Throws InputError "<origin>: '<table.key>' must be ... (got ...)" on a
/// type or enum mismatch. Relative paths are resolved against `base_dir` unless it is
/// empty.
bool assign_field(Config& config, std::string_view table, std::string_view key,
                  const toml::node& node, const std::string& origin,
                  const std::filesystem::path& base_dir);

/// Whether `table.key` exists and holds a string (so a bare --set word may be taken
/// as a string).
bool is_string_field(std::string_view table, std::string_view key);

/// "unknown key 'grains.cout' (did you mean 'grains.count'?)" for a key not in the
/// list (`table` empty for a key at the top level of the file).
std::string unknown_key_message(std::string_view table, std::string_view key);

/// "unknown table '[grain]' (did you mean '[grains]'?)".
std::string unknown_table_message(std::string_view table);

/// Whether `table` is one of the Config's tables.
bool is_config_table(std::string_view table);

/// A value as a user would recognise it: `string "six"`, `float 6.5`, `boolean true`.
std::string describe_node(const toml::node& node);

/// "file:7" from a source name and a toml++ region (just "file" if the line is unknown).
std::string location(std::string_view source_name, const toml::source_region& region);

}  // namespace granpipe::detail
