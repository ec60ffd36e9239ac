// The figures of a twin run (run/twin.hpp), into DIR/figures/: the phase-space separation
// with its fitted divergence rate, both energy histories, and the correlation of the two
// density fields when it was measured.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run/run_data.hpp"

namespace granpipe {

/// `twin`: twin.json (its divergence fit and epsilon); `t_s`, `separation`: d(t);
/// `a`, `b`: the two energy histories; `correlation_t_s`, `correlation`: r(t), empty when
/// not measured; `ext`: the figures' format (".png"). Throws when a file cannot be written.
void draw_twin_figures(const std::filesystem::path& dir, const nlohmann::json& twin,
                       const std::vector<double>& t_s, const std::vector<double>& separation,
                       const EnergySeries& a, const EnergySeries& b,
                       const std::vector<double>& correlation_t_s,
                       const std::vector<double>& correlation, const std::string& ext);

}  // namespace granpipe
