#include "integrate/gear.hpp"

namespace granpipe {

GearIntegrator::GearIntegrator(double dt_s, GearCoefficients c) : dt_(dt_s) {
    const double dt = dt_s;
    t1_ = dt;
    t2_ = dt * dt / 2.0;
    t3_ = dt * dt * dt / 6.0;
    t4_ = dt * dt * dt * dt / 24.0;
    t5_ = dt * dt * dt * dt * dt / 120.0;
    // Correction of the k-th derivative per unit acceleration error:
    // c_k * (dt^2/2) * k! / dt^k.
    const double half_dt2 = dt * dt / 2.0;
    const double factorial[6] = {1, 1, 2, 6, 24, 120};
    double dt_pow = 1.0;  // dt^k
    for (int k = 0; k < 6; ++k) {
        cp_[k] = c.position[k] * half_dt2 * factorial[k] / dt_pow;
        if (k < 4) cr_[k] = c.rotation[k] * half_dt2 * factorial[k] / dt_pow;
        dt_pow *= dt;
    }
}

void GearIntegrator::predict(Particles& p) const {
    const std::size_t n = p.n_grains;
    auto taylor = [&](double* __restrict x, double* __restrict v, double* __restrict a,
                      double* __restrict d3, double* __restrict d4, const double* __restrict d5) {
        for (std::size_t i = 0; i < n; ++i) {
            x[i] += t1_ * v[i] + t2_ * a[i] + t3_ * d3[i] + t4_ * d4[i] + t5_ * d5[i];
            v[i] += t1_ * a[i] + t2_ * d3[i] + t3_ * d4[i] + t4_ * d5[i];
            a[i] += t1_ * d3[i] + t2_ * d4[i] + t3_ * d5[i];
            d3[i] += t1_ * d4[i] + t2_ * d5[i];
            d4[i] += t1_ * d5[i];
        }
    };
    taylor(p.x.data(), p.vx.data(), p.ax.data(), p.x3.data(), p.x4.data(), p.x5.data());
    taylor(p.y.data(), p.vy.data(), p.ay.data(), p.y3.data(), p.y4.data(), p.y5.data());
    for (std::size_t i = 0; i < n; ++i) {
        p.angle[i] += t1_ * p.omega[i] + t2_ * p.alpha[i] + t3_ * p.angle3[i];
        p.omega[i] += t1_ * p.alpha[i] + t2_ * p.angle3[i];
        p.alpha[i] += t1_ * p.angle3[i];
    }
}

void GearIntegrator::correct(Particles& p) const {
    const std::size_t n = p.n_grains;
    auto gear = [&](const double* __restrict f, double* __restrict x, double* __restrict v,
                    double* __restrict a, double* __restrict d3, double* __restrict d4,
                    double* __restrict d5) {
        for (std::size_t i = 0; i < n; ++i) {
            const double err = f[i] * p.inv_mass[i] - a[i];
            x[i] += cp_[0] * err;
            v[i] += cp_[1] * err;
            a[i] += cp_[2] * err;
            d3[i] += cp_[3] * err;
            d4[i] += cp_[4] * err;
            d5[i] += cp_[5] * err;
        }
    };
    gear(p.fx.data(), p.x.data(), p.vx.data(), p.ax.data(), p.x3.data(), p.x4.data(), p.x5.data());
    gear(p.fy.data(), p.y.data(), p.vy.data(), p.ay.data(), p.y3.data(), p.y4.data(), p.y5.data());
    for (std::size_t i = 0; i < n; ++i) {
        const double err = p.torque[i] * p.inv_inertia[i] - p.alpha[i];
        p.angle[i] += cr_[0] * err;
        p.omega[i] += cr_[1] * err;
        p.alpha[i] += cr_[2] * err;
        p.angle3[i] += cr_[3] * err;
    }
}

void GearIntegrator::initialise(Particles& p) const {
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        p.ax[i] = p.fx[i] * p.inv_mass[i];
        p.ay[i] = p.fy[i] * p.inv_mass[i];
        p.alpha[i] = p.torque[i] * p.inv_inertia[i];
        p.x3[i] = p.y3[i] = p.x4[i] = p.y4[i] = p.x5[i] = p.y5[i] = 0.0;
        p.angle3[i] = 0.0;
    }
}

}  // namespace granpipe
