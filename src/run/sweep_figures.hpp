// The figures of a sweep (docs/sweeps.md, "Figures"), in DIR/figures, from its rows
// (run/sweep_collect.hpp): the regime map of the first two varied keys (or of the one),
// the fundamental diagram (mass flux against mean area fraction, one curve per value of
// pipe.width_m when it is varied, else one), and mass flux, mean speed, density
// fluctuation and plugs per sample against the first varied key when its values are
// numbers; each point the mean over its seeds with the standard error.
#pragma once

#include <filesystem>
#include <vector>

#include "run/sweep_collect.hpp"

namespace granpipe {

/// Draws the figures; returns the files written. Throws EnvironmentError in a build
/// without figures (run/figures_unavailable.cpp).
std::vector<std::filesystem::path> draw_sweep_figures(const SweepPlan& plan,
                                                      const std::vector<SweepRow>& rows);

}  // namespace granpipe
