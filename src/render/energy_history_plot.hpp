// The energy history of a run, like the paper's Fig. 4: translational kinetic
// energy E_k and rotational energy E_r against the time step, with the free-fall
// curve 1/2 M (g t)^2 for reference, on a linear and on a logarithmic panel, and the
// legend below them, off the curves.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace granpipe::render {

struct EnergyHistory {
    std::vector<std::int64_t> step;               ///< time steps of the samples, increasing
    std::vector<double> kinetic_J;                ///< E_k = sum 1/2 m v^2 of the grains, J
    std::vector<double> rotational_J;             ///< E_r = sum 1/2 I omega^2, J (may be empty)
    double total_grain_mass_kg = 0.0;             ///< M, for the free-fall curve (0: no curve)
    double gravity_m_s2 = 9.81;                   ///< g
    double dt_s = 1e-5;                           ///< time step, s (for the time axis in s)
    std::optional<std::int64_t> transition_step;  ///< marked by a vertical line
};

struct EnergyPlotOptions {
    std::string title = "Energy history";
    bool linear_panel = true;
    bool log_panel = true;
    double width_pt = 640.0;
    double png_pixels_per_point = 2.0;
};

/// Writes the figure to `path` (.png, .svg or .pdf). Throws std::invalid_argument
/// if the series lengths disagree or there are no samples.
void render_energy_history(const EnergyHistory& history, const std::filesystem::path& path,
                           const EnergyPlotOptions& options = {});

}  // namespace granpipe::render
