#include "scenario/initial_layout.hpp"

#include <cmath>

namespace granpipe {

Channel initial_channel(const Config& c) {
    const double wall_surface = c.pipe.wall == WallKind::Rough ? c.pipe.wall_radius_m : 0.0;
    return {c.pipe.length_m, wall_surface, c.pipe.width_m - wall_surface};
}

std::uint64_t expected_wall_grains(const Config& c) {
    if (c.pipe.wall != WallKind::Rough) return 0;
    // Each row holds at most L / s_min + 1 grains.
    const double per_row = std::floor(c.pipe.length_m / c.pipe.wall_spacing_min_m) + 1.0;
    return per_row >= 1e18 ? std::uint64_t{1} << 62 : 2 * static_cast<std::uint64_t>(per_row);
}

}  // namespace granpipe
