// Mass of a grain (docs/model.md, "Frame and geometry"): a sphere of the grain's
// radius and density, m = 4/3 pi r^3 rho, also for grains that move in a plane.
#pragma once

#include <numbers>

namespace granpipe {

/// kg, from radius (m) and density (kg/m^3).
inline double sphere_mass(double radius_m, double density_kg_m3) {
    return 4.0 / 3.0 * std::numbers::pi * radius_m * radius_m * radius_m * density_kg_m3;
}

}  // namespace granpipe
