// A scenario as a flat JSON object, "table.key" -> value, for records that are compared
// key by key (ensemble.json, compare.json): every key of scenario/config_fields.hpp,
// numbers as numbers (non-finite ones as "inf", "-inf", "nan"), enums and choices by
// their file spelling.
#pragma once

#include <nlohmann/json.hpp>

#include "scenario/config.hpp"

namespace granpipe {

/// Every key of `config` with its value.
nlohmann::json config_record(const Config& config);

/// The keys whose values differ between two records (or that one lacks): "key" ->
/// {"a": value or null, "b": value or null}, in key order.
nlohmann::json config_differences(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace granpipe
