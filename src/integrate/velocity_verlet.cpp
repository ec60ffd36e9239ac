#include "integrate/velocity_verlet.hpp"

namespace granpipe {

namespace {

// The two halves of a step for grain i, written once: the fused form is the corrector's
// half followed by the predictor's, and the forecast is the predictor's arithmetic.

/// The predictor: the first half kick, then the drift.
inline void kick_and_drift(Particles& p, std::size_t i, double half, double dt) {
    p.vx[i] += half * p.ax[i];
    p.vy[i] += half * p.ay[i];
    p.omega[i] += half * p.alpha[i];
    p.x[i] += dt * p.vx[i];
    p.y[i] += dt * p.vy[i];
    p.angle[i] += dt * p.omega[i];
}

/// The corrector: the new accelerations, then the second half kick.
inline void accelerate_and_kick(Particles& p, std::size_t i, double half) {
    p.ax[i] = p.fx[i] * p.inv_mass[i];
    p.ay[i] = p.fy[i] * p.inv_mass[i];
    p.alpha[i] = p.torque[i] * p.inv_inertia[i];
    p.vx[i] += half * p.ax[i];
    p.vy[i] += half * p.ay[i];
    p.omega[i] += half * p.alpha[i];
}

}  // namespace

void VelocityVerletIntegrator::predict_range(Particles& p, std::size_t b, std::size_t e) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = b; i < e; ++i) kick_and_drift(p, i, half, dt_);
}

void VelocityVerletIntegrator::correct_range(Particles& p, std::size_t b, std::size_t e) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = b; i < e; ++i) accelerate_and_kick(p, i, half);
}

void VelocityVerletIntegrator::forecast_range(const Particles& p, std::size_t b, std::size_t e,
                                              double* next_x, double* next_y) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = b; i < e; ++i) {
        // kick_and_drift's arithmetic, without the stores.
        next_x[i - b] = p.x[i] + dt_ * (p.vx[i] + half * p.ax[i]);
        next_y[i - b] = p.y[i] + dt_ * (p.vy[i] + half * p.ay[i]);
    }
}

void VelocityVerletIntegrator::correct_and_predict_range(Particles& p, std::size_t b,
                                                         std::size_t e) const {
    const double half = 0.5 * dt_;
    for (std::size_t i = b; i < e; ++i) {
        accelerate_and_kick(p, i, half);
        kick_and_drift(p, i, half, dt_);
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
