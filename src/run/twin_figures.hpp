// The figures of a twin run (run/twin.hpp), into DIR/figures/: the phase-space separation
// with its fitted divergence rate, both energy histories, and the correlation of the two
// density fields when it was measured.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "run/run_data.hpp"
#include "run/twin_json.hpp"

namespace granpipe {

/// `twin`: the results of twin.json (its divergence fit, epsilon, the density
/// correlation when measured); `t_s`, `separation`: d(t); `a`, `b`: the two energy
/// histories; `ext`: the figures' format (".png"). Throws when a file cannot be written.
void draw_twin_figures(const std::filesystem::path& dir, const TwinResult& twin,
                       const std::vector<double>& t_s, const std::vector<double>& separation,
                       const EnergySeries& a, const EnergySeries& b, const std::string& ext);

}  // namespace granpipe
