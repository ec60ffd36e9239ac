// Initial grain positions: no overlap, spread homogeneously along the whole pipe
// (docs/model.md, "Initial state"). Grains are packed lane by lane (lanes across the pipe,
// neighbouring lanes staggered), then the packing is stretched along x to fill L;
// stretching never brings two grains closer, so no overlap appears, across the seam
// included.
#pragma once

#include <cstddef>
#include <vector>

namespace granpipe {

struct Channel {
    double length_m;  ///< periodic length L
    double y_lo_m;    ///< lowest y a grain surface may reach (top of the lower wall)
    double y_hi_m;    ///< highest y a grain surface may reach
};

struct Placement {
    std::vector<double> x, y;
};

/// Places grains of the given radii. Throws InputError naming how many fit (the most
/// grains of these radii, in this order, the packing places) when they do not fit.
Placement place_grains(const std::vector<double>& radii, const Channel& channel);

/// The most grains of one radius the packing of place_grains fits into the channel,
/// counting no further than `up_to` (the count is O(answer)): the rule of
/// "grains.count fits" for equal radii, the same number place_grains reports.
std::size_t lane_packing_capacity(double radius_m, const Channel& channel, std::size_t up_to);

}  // namespace granpipe
