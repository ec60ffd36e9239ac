#include "observe/density_field.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace granpipe {

DensityBins make_density_bins(double length_m, double bin_m, double free_width_m) {
    // Counted in floating point (1.55e-9 m bins once overflowed the int); validate()
    // keeps the count at most 1e6 (scenario/config_validate.hpp, kMaxDensityBins).
    const double count = std::round(length_m / bin_m);
    const int bins = count >= 1.0 ? static_cast<int>(std::min(count, double{INT32_MAX})) : 1;
    return {length_m, bins, free_width_m};
}

double disc_area_left_of(double u, double r) {
    if (u <= -r) return 0.0;
    if (u >= r) return std::numbers::pi * r * r;
    return r * r * std::acos(-u / r) + u * std::sqrt(r * r - u * u);
}

void area_fraction(const Particles& p, const DensityBins& bins, std::vector<double>& phi) {
    phi.assign(static_cast<std::size_t>(bins.bins), 0.0);
    const double w = bins.bin_width(), L = bins.length_m;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        const double r = p.radius[i];
        const double xc = p.x[i] - L * std::floor(p.x[i] / L);
        // Bins touched: from floor((xc - r)/w) to floor((xc + r)/w), possibly wrapping.
        const auto first = static_cast<long>(std::floor((xc - r) / w));
        const auto last = static_cast<long>(std::floor((xc + r) / w));
        double left = 0.0;  // area left of the current bin's lower edge
        for (long b = first; b <= last; ++b) {
            const double right = disc_area_left_of((b + 1) * w - xc, r);
            const long wrapped = ((b % bins.bins) + bins.bins) % bins.bins;
            phi[static_cast<std::size_t>(wrapped)] += right - left;
            left = right;
        }
    }
    const double cell_area = w * bins.free_width_m;
    for (double& v : phi) v /= cell_area;
}

double centre_of_mass_x(const Particles& p, double length_m) {
    double sum = 0.0, mass = 0.0;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        sum += p.mass[i] * (p.x[i] + static_cast<double>(p.image[i]) * length_m);
        mass += p.mass[i];
    }
    return mass > 0.0 ? sum / mass : 0.0;
}

}  // namespace granpipe
