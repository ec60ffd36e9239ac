#include "integrate/velocity_verlet.hpp"

namespace granpipe {

void VelocityVerletIntegrator::predict_range(Particles& p, std::size_t b, std::size_t e) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = b; i < e; ++i) {
        p.vx[i] += half * p.ax[i];
        p.vy[i] += half * p.ay[i];
        p.omega[i] += half * p.alpha[i];
        p.x[i] += dt_ * p.vx[i];
        p.y[i] += dt_ * p.vy[i];
        p.angle[i] += dt_ * p.omega[i];
    }
}

void VelocityVerletIntegrator::correct_range(Particles& p, std::size_t b, std::size_t e,
                                             double* next_x, double* next_y) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = b; i < e; ++i) {
        p.ax[i] = p.fx[i] * p.inv_mass[i];
        p.ay[i] = p.fy[i] * p.inv_mass[i];
        p.alpha[i] = p.torque[i] * p.inv_inertia[i];
        p.vx[i] += half * p.ax[i];
        p.vy[i] += half * p.ay[i];
        p.omega[i] += half * p.alpha[i];
        // predict_range's arithmetic, without the stores.
        next_x[i - b] = p.x[i] + dt_ * (p.vx[i] + half * p.ax[i]);
        next_y[i - b] = p.y[i] + dt_ * (p.vy[i] + half * p.ay[i]);
    }
}

void VelocityVerletIntegrator::correct_and_predict_range(Particles& p, std::size_t b,
                                                         std::size_t e) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = b; i < e; ++i) {
        p.ax[i] = p.fx[i] * p.inv_mass[i];
        p.ay[i] = p.fy[i] * p.inv_mass[i];
        p.alpha[i] = p.torque[i] * p.inv_inertia[i];
        p.vx[i] += half * p.ax[i];  // the step's second half kick
        p.vy[i] += half * p.ay[i];
        p.omega[i] += half * p.alpha[i];
        p.vx[i] += half * p.ax[i];  // the next step's first
        p.vy[i] += half * p.ay[i];
        p.omega[i] += half * p.alpha[i];
        p.x[i] += dt_ * p.vx[i];
        p.y[i] += dt_ * p.vy[i];
        p.angle[i] += dt_ * p.omega[i];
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
