// The rough pipe wall of docs/model.md ("Frame and geometry"): a row of fixed spheres along
// a periodic length L at random centre spacings drawn uniformly from [s_min, s_max],
// including the wrap-around gap, so the wall is seamless across the period.
#pragma once

#include <vector>

#include "core/random.hpp"

namespace granpipe {

/// Centre x positions (m) in [0, L), first at 0, every gap (the wrap gap L - x_last
/// too) in [s_min, s_max]. Rejection sampling keeps each gap exactly uniform until the
/// closing one; throws InputError when no such row exists (L < s_min).
std::vector<double> rough_wall_positions(double length_m, double spacing_min_m,
                                         double spacing_max_m, Random& rng);

}  // namespace granpipe
