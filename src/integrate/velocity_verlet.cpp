#include "integrate/velocity_verlet.hpp"

namespace granpipe {

void VelocityVerletIntegrator::predict(Particles& p) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        p.vx[i] += half * p.ax[i];
        p.vy[i] += half * p.ay[i];
        p.omega[i] += half * p.alpha[i];
        p.x[i] += dt_ * p.vx[i];
        p.y[i] += dt_ * p.vy[i];
        p.angle[i] += dt_ * p.omega[i];
    }
}

void VelocityVerletIntegrator::correct(Particles& p) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        p.ax[i] = p.fx[i] * p.inv_mass[i];
        p.ay[i] = p.fy[i] * p.inv_mass[i];
        p.alpha[i] = p.torque[i] * p.inv_inertia[i];
        p.vx[i] += half * p.ax[i];
        p.vy[i] += half * p.ay[i];
        p.omega[i] += half * p.alpha[i];
    }
}

void VelocityVerletIntegrator::initialise(Particles& p) const {
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        p.ax[i] = p.fx[i] * p.inv_mass[i];
        p.ay[i] = p.fy[i] * p.inv_mass[i];
        p.alpha[i] = p.torque[i] * p.inv_inertia[i];
    }
}

}  // namespace granpipe
