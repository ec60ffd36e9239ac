// Energies and momenta of the mobile grains (docs/model.md, "What the paper reports", 1).
#pragma once

#include "state/particles.hpp"

namespace granpipe {

struct Energies {
    double kinetic = 0.0;     ///< translational, sum 1/2 m v^2 (J)
    double rotational = 0.0;  ///< sum 1/2 I omega^2 (J)
    double axial = 0.0;       ///< sum 1/2 m v_x^2 (J)
    double transverse = 0.0;  ///< sum 1/2 m v_y^2 (J)
};

/// Sums over the owned grains in index order (fixed order: bit-reproducible).
Energies compute_energies(const Particles& p);

struct Momenta {
    double px = 0.0, py = 0.0;  ///< total linear momentum (kg m/s)
    double angular = 0.0;       ///< orbital about the origin plus spin (kg m^2/s)
};

/// Total momentum and angular momentum of the owned grains (positions as stored, not
/// wrapped: meaningful without periodic walls, as in the conservation tests).
Momenta compute_momenta(const Particles& p);

/// Total mass of the owned grains (kg).
double total_grain_mass(const Particles& p);

}  // namespace granpipe
