#include "geometry/grain_placement.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"

namespace granpipe {

Placement place_grains(const std::vector<double>& radii, const Channel& channel) {
    const std::size_t n = radii.size();
    Placement out;
    out.x.resize(n);
    out.y.resize(n);
    if (n == 0) return out;
    const double r_mean = std::accumulate(radii.begin(), radii.end(), 0.0) / n;
    const double r_max = *std::max_element(radii.begin(), radii.end());
    const double width = channel.y_hi_m - channel.y_lo_m;
    if (width < 2.0 * r_max) {
        throw InputError(
            fmt::format("the pipe is too narrow: free width {} m between the walls, largest grain "
                        "diameter {} m",
                        width, 2.0 * r_max));
    }
    const double gap = 0.01 * r_mean;  // clearance between grains and from the walls
    const int lanes = std::max(1, static_cast<int>(std::floor(width / (2.0 * r_mean))));

    // Lanes share the spare width equally: the clearance between a wall and the next
    // lane equals the clearance between two lanes (for grains of the mean radius), so no
    // grain starts next to a wall and the first collisions come late.
    const double clearance = std::max(gap, (width - 2.0 * r_mean * lanes) / (lanes + 1));
    // A grain in a wall lane keeps the clearance from its wall whatever its radius: a
    // large grain moves inward by r - r_mean, so no polydisperse grain starts touching a
    // wall (equal radii keep the lane centres exactly).
    const bool equal_radii = r_max == *std::min_element(radii.begin(), radii.end());
    auto lane_y = [&](int lane, double r) {
        double centre = channel.y_lo_m + clearance * (lane + 1) + r_mean * (2 * lane + 1);
        if (!equal_radii && lanes > 1 && lane == 0) centre += r - r_mean;
        if (!equal_radii && lanes > 1 && lane == lanes - 1) centre -= r - r_mean;
        const double lo = channel.y_lo_m + r + gap, hi = channel.y_hi_m - r - gap;
        return hi <= lo ? 0.5 * (channel.y_lo_m + channel.y_hi_m) : std::clamp(centre, lo, hi);
    };

    // Sequential packing: grain k in lane k % lanes, as far left in its lane as it goes
    // without touching an earlier grain. Earlier grains that can touch are among the last
    // few placed, since every lane advances at the same pace.
    std::vector<double> cursor(lanes);
    for (int l = 0; l < lanes; ++l) cursor[l] = 2.0 * r_mean * l / lanes;
    const std::size_t look_back = 4 * static_cast<std::size_t>(lanes) + 4;
    for (std::size_t k = 0; k < n; ++k) {
        const int lane = static_cast<int>(k % lanes);
        const double r = radii[k];
        const double y = lane_y(lane, r);
        double x = cursor[lane];
        for (bool moved = true; moved;) {
            moved = false;
            for (std::size_t m = k > look_back ? k - look_back : 0; m < k; ++m) {
                const double dy = y - out.y[m];
                const double reach = r + radii[m] + gap;
                if (std::fabs(dy) >= reach) continue;
                const double dx_min = std::sqrt(reach * reach - dy * dy);
                if (std::fabs(x - out.x[m]) < dx_min) {
                    x = out.x[m] + dx_min * (1.0 + 1e-9);  // strictly past, despite round-off
                    moved = true;
                }
            }
        }
        out.x[k] = x;
        out.y[k] = y;
        cursor[lane] = x + 2.0 * r + gap;  // the lane's next grain starts past this one
    }

    double start = out.x[0] - radii[0], end = out.x[0] + radii[0];
    for (std::size_t k = 0; k < n; ++k) {
        start = std::min(start, out.x[k] - radii[k]);
        end = std::max(end, out.x[k] + radii[k]);
    }
    const double needed = end - start + gap;
    if (needed > channel.length_m) {
        const auto fit = static_cast<long>(std::floor(n * channel.length_m / needed));
        throw InputError(fmt::format(
            "grains.count = {} grains do not fit into the pipe without overlap: they need {:.4g} m "
            "of pipe, pipe.length_m = {:.4g} m; at most about {} fit",
            n, needed, channel.length_m, fit));
    }
    const double stretch = channel.length_m / needed;
    for (double& x : out.x) x = (x - start) * stretch;
    return out;
}

}  // namespace granpipe
