#include "integrate/gear.hpp"

#include <cmath>

#include "integrate/parallel_range.hpp"
#include "state/vector_clones.hpp"

namespace granpipe {

namespace {

/// A higher Nordsieck derivative this small carries no information (it is 10^200 below
/// anything physical; its contribution to x, v or a underflows), but once it decays into
/// the subnormal range every operation on it costs ~100 cycles on x86. Flushing it to
/// zero keeps the integrator on the fast path and leaves every normal-range value, and so
/// positions and velocities, unchanged bit for bit (tests/perf/golden_test.cpp).
constexpr double kNegligible = 1e-200;

inline double flush_negligible(double v) {
    return std::fabs(v) < kNegligible ? 0.0 : v;
}

}  // namespace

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

namespace {

// Taylor step of one coordinate's Nordsieck vector (unscaled derivatives), i in [b, e).
void taylor_step(std::size_t b, std::size_t e, const double t[6], double* __restrict x,
                 double* __restrict v, double* __restrict a, double* __restrict d3,
                 double* __restrict d4, const double* __restrict d5) {
    const double t1 = t[1], t2 = t[2], t3 = t[3], t4 = t[4], t5 = t[5];
    for (std::size_t i = b; i < e; ++i) {
        x[i] += t1 * v[i] + t2 * a[i] + t3 * d3[i] + t4 * d4[i] + t5 * d5[i];
        v[i] += t1 * a[i] + t2 * d3[i] + t3 * d4[i] + t4 * d5[i];
        a[i] += t1 * d3[i] + t2 * d4[i] + t3 * d5[i];
        d3[i] += t1 * d4[i] + t2 * d5[i];
        d4[i] += t1 * d5[i];
    }
}

void taylor_step_rotation(std::size_t b, std::size_t e, const double t[6], double* __restrict angle,
                          double* __restrict omega, double* __restrict alpha,
                          const double* __restrict angle3) {
    const double t1 = t[1], t2 = t[2], t3 = t[3];
    for (std::size_t i = b; i < e; ++i) {
        angle[i] += t1 * omega[i] + t2 * alpha[i] + t3 * angle3[i];
        omega[i] += t1 * alpha[i] + t2 * angle3[i];
        alpha[i] += t1 * angle3[i];
    }
}

// Corrector of one coordinate: err = F/m - a_predicted, each derivative moves by c_k err.
void gear_correct(std::size_t b, std::size_t e, const double* c, const double* __restrict f,
                  const double* __restrict inv_mass, double* __restrict x, double* __restrict v,
                  double* __restrict a, double* __restrict d3, double* __restrict d4,
                  double* __restrict d5) {
    const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4], c5 = c[5];
    for (std::size_t i = b; i < e; ++i) {
        const double err = f[i] * inv_mass[i] - a[i];
        x[i] += c0 * err;
        v[i] += c1 * err;
        a[i] += c2 * err;
        d3[i] = flush_negligible(d3[i] + c3 * err);
        d4[i] = flush_negligible(d4[i] + c4 * err);
        d5[i] = flush_negligible(d5[i] + c5 * err);
    }
}

void gear_correct_rotation(std::size_t b, std::size_t e, const double* c,
                           const double* __restrict torque, const double* __restrict inv_inertia,
                           double* __restrict angle, double* __restrict omega,
                           double* __restrict alpha, double* __restrict angle3) {
    const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];
    for (std::size_t i = b; i < e; ++i) {
        const double err = torque[i] * inv_inertia[i] - alpha[i];
        angle[i] += c0 * err;
        omega[i] += c1 * err;
        alpha[i] += c2 * err;
        angle3[i] = flush_negligible(angle3[i] + c3 * err);
    }
}

// --- the fused form (integrator.hpp): the same arithmetic, one pass ---------------------
// Each expression below is written exactly as in taylor_step and gear_correct (same
// operands, same order; -ffp-contract=off), so the fused step gives the same bits as
// predict followed by correct.
//
// These loops are element-wise, so they are also compiled for AVX2 and AVX-512
// (integrate/vector_clones.hpp): the same bits as the SSE2 baseline, fewer instructions.

// Taylor step of x and v only, into separate outputs.
GRANPIPE_VECTOR_CLONES
void taylor_xv(std::size_t b, std::size_t e, const double t[6], const double* __restrict x,
               const double* __restrict v, const double* __restrict a, const double* __restrict d3,
               const double* __restrict d4, const double* __restrict d5, double* __restrict x_out,
               double* __restrict v_out) {
    const double t1 = t[1], t2 = t[2], t3 = t[3], t4 = t[4], t5 = t[5];
    for (std::size_t i = b; i < e; ++i) {
        x_out[i] = x[i] + (t1 * v[i] + t2 * a[i] + t3 * d3[i] + t4 * d4[i] + t5 * d5[i]);
        v_out[i] = v[i] + (t1 * a[i] + t2 * d3[i] + t3 * d4[i] + t4 * d5[i]);
    }
}

GRANPIPE_VECTOR_CLONES
void taylor_omega(std::size_t b, std::size_t e, const double t[6], const double* __restrict omega,
                  const double* __restrict alpha, const double* __restrict angle3,
                  double* __restrict omega_out) {
    const double t1 = t[1], t2 = t[2];
    for (std::size_t i = b; i < e; ++i) {
        omega_out[i] = omega[i] + (t1 * alpha[i] + t2 * angle3[i]);
    }
}

// One coordinate: x, v hold the prediction (from the staged arrays); a, d3, d4, d5 hold the
// last corrected history. Completes the prediction of a, d3, d4, corrects all six, and
// writes the next prediction of x and v to x_next, v_next.
GRANPIPE_VECTOR_CLONES
void fused_coordinate(std::size_t b, std::size_t e, const double t[6], const double* c,
                      const double* __restrict f, const double* __restrict inv_mass,
                      double* __restrict x, double* __restrict v, double* __restrict a,
                      double* __restrict d3, double* __restrict d4, double* __restrict d5,
                      double* __restrict x_next, double* __restrict v_next) {
    const double t1 = t[1], t2 = t[2], t3 = t[3], t4 = t[4], t5 = t[5];
    const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3], c4 = c[4], c5 = c[5];
    for (std::size_t i = b; i < e; ++i) {
        // Prediction (taylor_step) of a, d3, d4 from the corrected history.
        const double a_p = a[i] + (t1 * d3[i] + t2 * d4[i] + t3 * d5[i]);
        const double d3_p = d3[i] + (t1 * d4[i] + t2 * d5[i]);
        const double d4_p = d4[i] + t1 * d5[i];
        const double d5_p = d5[i];
        // Correction (gear_correct).
        const double err = f[i] * inv_mass[i] - a_p;
        const double xc = x[i] + c0 * err;
        const double vc = v[i] + c1 * err;
        const double ac = a_p + c2 * err;
        const double d3c = flush_negligible(d3_p + c3 * err);
        const double d4c = flush_negligible(d4_p + c4 * err);
        const double d5c = flush_negligible(d5_p + c5 * err);
        x[i] = xc;
        v[i] = vc;
        a[i] = ac;
        d3[i] = d3c;
        d4[i] = d4c;
        d5[i] = d5c;
        // Next prediction (taylor_step) of x and v.
        x_next[i] = xc + (t1 * vc + t2 * ac + t3 * d3c + t4 * d4c + t5 * d5c);
        v_next[i] = vc + (t1 * ac + t2 * d3c + t3 * d4c + t4 * d5c);
    }
}

// Rotation: omega holds the prediction, omega_hist the last corrected omega (the angle's
// prediction needs it), angle, alpha, angle3 the corrected history. omega_hist receives
// the next prediction.
GRANPIPE_VECTOR_CLONES
void fused_rotation(std::size_t b, std::size_t e, const double t[6], const double* c,
                    const double* __restrict torque, const double* __restrict inv_inertia,
                    double* __restrict angle, double* __restrict omega, double* __restrict alpha,
                    double* __restrict angle3, double* __restrict omega_hist) {
    const double t1 = t[1], t2 = t[2], t3 = t[3];
    const double c0 = c[0], c1 = c[1], c2 = c[2], c3 = c[3];
    for (std::size_t i = b; i < e; ++i) {
        const double angle_p = angle[i] + (t1 * omega_hist[i] + t2 * alpha[i] + t3 * angle3[i]);
        const double alpha_p = alpha[i] + t1 * angle3[i];
        const double angle3_p = angle3[i];
        const double err = torque[i] * inv_inertia[i] - alpha_p;
        const double angle_c = angle_p + c0 * err;
        const double omega_c = omega[i] + c1 * err;
        const double alpha_c = alpha_p + c2 * err;
        const double angle3_c = flush_negligible(angle3_p + c3 * err);
        angle[i] = angle_c;
        omega[i] = omega_c;
        alpha[i] = alpha_c;
        angle3[i] = angle3_c;
        omega_hist[i] = omega_c + (t1 * alpha_c + t2 * angle3_c);
    }
}

}  // namespace

void GearIntegrator::predict_staged(const Particles& p, StagedMotion& out) const {
    const double t[6] = {1.0, t1_, t2_, t3_, t4_, t5_};
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
        taylor_xv(b, e, t, p.x.data(), p.vx.data(), p.ax.data(), p.x3.data(), p.x4.data(),
                  p.x5.data(), out.x.data(), out.vx.data());
        taylor_xv(b, e, t, p.y.data(), p.vy.data(), p.ay.data(), p.y3.data(), p.y4.data(),
                  p.y5.data(), out.y.data(), out.vy.data());
        taylor_omega(b, e, t, p.omega.data(), p.alpha.data(), p.angle3.data(), out.omega.data());
    });
}

void GearIntegrator::correct_and_predict_range(Particles& p, StagedMotion& history, std::size_t b,
                                               std::size_t e) const {
    const double t[6] = {1.0, t1_, t2_, t3_, t4_, t5_};
    fused_coordinate(b, e, t, cp_.data(), p.fx.data(), p.inv_mass.data(), p.x.data(), p.vx.data(),
                     p.ax.data(), p.x3.data(), p.x4.data(), p.x5.data(), history.x.data(),
                     history.vx.data());
    fused_coordinate(b, e, t, cp_.data(), p.fy.data(), p.inv_mass.data(), p.y.data(), p.vy.data(),
                     p.ay.data(), p.y3.data(), p.y4.data(), p.y5.data(), history.y.data(),
                     history.vy.data());
    fused_rotation(b, e, t, cr_.data(), p.torque.data(), p.inv_inertia.data(), p.angle.data(),
                   p.omega.data(), p.alpha.data(), p.angle3.data(), history.omega.data());
}

void GearIntegrator::predict(Particles& p) const {
    const double t[6] = {1.0, t1_, t2_, t3_, t4_, t5_};
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
        taylor_step(b, e, t, p.x.data(), p.vx.data(), p.ax.data(), p.x3.data(), p.x4.data(),
                    p.x5.data());
        taylor_step(b, e, t, p.y.data(), p.vy.data(), p.ay.data(), p.y3.data(), p.y4.data(),
                    p.y5.data());
        taylor_step_rotation(b, e, t, p.angle.data(), p.omega.data(), p.alpha.data(),
                             p.angle3.data());
    });
}

void GearIntegrator::correct(Particles& p) const {
    parallel_range(p.n_grains, [&](std::size_t b, std::size_t e) {
        gear_correct(b, e, cp_.data(), p.fx.data(), p.inv_mass.data(), p.x.data(), p.vx.data(),
                     p.ax.data(), p.x3.data(), p.x4.data(), p.x5.data());
        gear_correct(b, e, cp_.data(), p.fy.data(), p.inv_mass.data(), p.y.data(), p.vy.data(),
                     p.ay.data(), p.y3.data(), p.y4.data(), p.y5.data());
        gear_correct_rotation(b, e, cr_.data(), p.torque.data(), p.inv_inertia.data(),
                              p.angle.data(), p.omega.data(), p.alpha.data(), p.angle3.data());
    });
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
