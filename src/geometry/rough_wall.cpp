#include "geometry/rough_wall.hpp"

#include <fmt/format.h>

#include "core/error.hpp"

namespace granpipe {

std::vector<double> rough_wall_positions(double length_m, double spacing_min_m,
                                         double spacing_max_m, Random& rng) {
    if (length_m < spacing_min_m) {
        throw InputError(fmt::format(
            "pipe.length_m = {} is shorter than one wall spacing (pipe.wall_spacing_min_m = {})",
            length_m, spacing_min_m));
    }
    std::vector<double> xs;
    constexpr int kAttempts = 10000;
    for (int attempt = 0; attempt < kAttempts; ++attempt) {
        xs.assign(1, 0.0);
        double x = 0.0;
        // Draw gaps while the remainder could still take more than one gap.
        while (length_m - x > spacing_max_m) {
            x += rng.uniform(spacing_min_m, spacing_max_m);
            if (length_m - x >= spacing_min_m) xs.push_back(x);
        }
        const double closing = length_m - xs.back();
        if (closing >= spacing_min_m && closing <= spacing_max_m) return xs;
    }
    throw InputError(
        fmt::format("no rough wall with spacings in [{}, {}] m closes over pipe.length_m = {} m",
                    spacing_min_m, spacing_max_m, length_m));
}

}  // namespace granpipe
