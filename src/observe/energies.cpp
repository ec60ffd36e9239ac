#include "observe/energies.hpp"

namespace granpipe {

Energies compute_energies(const Particles& p) {
    Energies e;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        const double axial = 0.5 * p.mass[i] * p.vx[i] * p.vx[i];
        const double transverse = 0.5 * p.mass[i] * p.vy[i] * p.vy[i];
        e.axial += axial;
        e.transverse += transverse;
        e.kinetic += axial + transverse;
        e.rotational += 0.5 * p.omega[i] * p.omega[i] / p.inv_inertia[i];
    }
    return e;
}

Momenta compute_momenta(const Particles& p) {
    Momenta m;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        m.px += p.mass[i] * p.vx[i];
        m.py += p.mass[i] * p.vy[i];
        m.angular +=
            p.mass[i] * (p.x[i] * p.vy[i] - p.y[i] * p.vx[i]) + p.omega[i] / p.inv_inertia[i];
    }
    return m;
}

double total_grain_mass(const Particles& p) {
    double m = 0.0;
    for (std::size_t i = 0; i < p.n_grains; ++i) m += p.mass[i];
    return m;
}

}  // namespace granpipe
