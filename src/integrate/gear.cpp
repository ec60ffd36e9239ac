#include "integrate/gear.hpp"

#include <cmath>
#include <type_traits>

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

GearIntegrator::GearIntegrator(double dt_s, GearCoefficients c) {
    const double dt = dt_s;
    taylor_ = {dt, dt * dt / 2.0, dt * dt * dt / 6.0, dt * dt * dt * dt / 24.0,
               dt * dt * dt * dt * dt / 120.0};
    // Correction of the k-th derivative per unit acceleration error:
    // c_k * (dt^2/2) * k! / dt^k.
    const double half_dt2 = dt * dt / 2.0;
    const double factorial[6] = {1, 1, 2, 6, 24, 120};
    double cp[6] = {}, cr[6] = {};
    double dt_pow = 1.0;  // dt^k
    for (int k = 0; k < 6; ++k) {
        cp[k] = c.position[k] * half_dt2 * factorial[k] / dt_pow;
        if (k < 4) cr[k] = c.rotation[k] * half_dt2 * factorial[k] / dt_pow;
        dt_pow *= dt;
    }
    position_ = {cp[0], cp[1], cp[2], cp[3], cp[4], cp[5]};
    rotation_ = {cr[0], cr[1], cr[2], cr[3], 0.0, 0.0};
}

namespace {

// The loops below are element-wise, so they are also compiled for AVX2 and AVX-512
// (state/vector_clones.hpp): the same bits as the SSE2 baseline, fewer instructions.
// Each formula is written once, below, and the loops combine them (-ffp-contract=off):
// the fused corrector-predictor gives the bits of the corrector followed by the
// predictor, and the forecast position is the one the predictor then computes.

// The factors are passed by value: the loops hold them in registers (a pointer could
// alias the arrays they store to).
using Taylor = GearIntegrator::Taylor;
using Corrector = GearIntegrator::Corrector;

/// One coordinate's Nordsieck vector (x, v, a, x3, x4, x5) and one angle's (angle, omega,
/// alpha, angle3).
struct Motion {
    double x, v, a, d3, d4, d5;
};
struct Spin {
    double angle, omega, alpha, angle3;
};

inline double taylor_position(const Taylor& t, const Motion& m) {
    return m.x + (t.t1 * m.v + t.t2 * m.a + t.t3 * m.d3 + t.t4 * m.d4 + t.t5 * m.d5);
}

/// The predictor: the Taylor series of the derivatives.
inline Motion predicted(const Taylor& t, const Motion& m) {
    return {taylor_position(t, m),
            m.v + (t.t1 * m.a + t.t2 * m.d3 + t.t3 * m.d4 + t.t4 * m.d5),
            m.a + (t.t1 * m.d3 + t.t2 * m.d4 + t.t3 * m.d5),
            m.d3 + (t.t1 * m.d4 + t.t2 * m.d5),
            m.d4 + t.t1 * m.d5,
            m.d5};
}
inline Spin predicted(const Taylor& t, const Spin& s) {
    return {s.angle + (t.t1 * s.omega + t.t2 * s.alpha + t.t3 * s.angle3),
            s.omega + (t.t1 * s.alpha + t.t2 * s.angle3), s.alpha + t.t1 * s.angle3, s.angle3};
}

/// The corrector: err = F/m - a_predicted, each derivative moves by c_k err.
inline Motion corrected(const Corrector& c, double acceleration, const Motion& m) {
    const double err = acceleration - m.a;
    return {m.x + c.c0 * err,
            m.v + c.c1 * err,
            m.a + c.c2 * err,
            flush_negligible(m.d3 + c.c3 * err),
            flush_negligible(m.d4 + c.c4 * err),
            flush_negligible(m.d5 + c.c5 * err)};
}
inline Spin corrected(const Corrector& c, double acceleration, const Spin& s) {
    const double err = acceleration - s.alpha;
    return {s.angle + c.c0 * err, s.omega + c.c1 * err, s.alpha + c.c2 * err,
            flush_negligible(s.angle3 + c.c3 * err)};
}

/// One coordinate's arrays (x, v, a, x3, x4, x5), writable (Value = double) or read only
/// (const double), and one angle's.
template <typename Value>
struct MotionArraysOf {
    Value* __restrict x;
    Value* __restrict v;
    Value* __restrict a;
    Value* __restrict d3;
    Value* __restrict d4;
    Value* __restrict d5;
    Motion load(std::size_t i) const { return {x[i], v[i], a[i], d3[i], d4[i], d5[i]}; }
    void store(std::size_t i, const Motion& m) const {
        x[i] = m.x;
        v[i] = m.v;
        a[i] = m.a;
        d3[i] = m.d3;
        d4[i] = m.d4;
        d5[i] = m.d5;
    }
};
struct SpinArrays {
    double* __restrict angle;
    double* __restrict omega;
    double* __restrict alpha;
    double* __restrict angle3;
    Spin load(std::size_t i) const { return {angle[i], omega[i], alpha[i], angle3[i]}; }
    void store(std::size_t i, const Spin& s) const {
        angle[i] = s.angle;
        omega[i] = s.omega;
        alpha[i] = s.alpha;
        angle3[i] = s.angle3;
    }
};

// Predictor of [b, e), in place.
template <typename Arrays>
GRANPIPE_VECTOR_CLONES void predict_loop(std::size_t b, std::size_t e, const Taylor t,
                                         const Arrays m) {
    for (std::size_t i = b; i < e; ++i) m.store(i, predicted(t, m.load(i)));
}

// Corrector of [b, e), in place; force * inverse mass (or torque * inverse inertia) is the
// acceleration.
template <typename Arrays>
GRANPIPE_VECTOR_CLONES void correct_loop(std::size_t b, std::size_t e, const Corrector c,
                                         const double* __restrict f,
                                         const double* __restrict inv_mass, const Arrays m) {
    for (std::size_t i = b; i < e; ++i) m.store(i, corrected(c, f[i] * inv_mass[i], m.load(i)));
}

// The positions the predictor would give [b, e), into next[i - b].
GRANPIPE_VECTOR_CLONES
void forecast_loop(std::size_t b, std::size_t e, const Taylor t,
                   const MotionArraysOf<const double> m, double* __restrict next) {
    for (std::size_t i = b; i < e; ++i) next[i - b] = taylor_position(t, m.load(i));
}

// The corrector and then the predictor, in one pass.
template <typename Arrays>
GRANPIPE_VECTOR_CLONES void correct_predict_loop(std::size_t b, std::size_t e, const Taylor t,
                                                 const Corrector c, const double* __restrict f,
                                                 const double* __restrict inv_mass,
                                                 const Arrays m) {
    for (std::size_t i = b; i < e; ++i) {
        m.store(i, predicted(t, corrected(c, f[i] * inv_mass[i], m.load(i))));
    }
}

}  // namespace

namespace {
/// The arrays of a store (writable) or of a const store (read only).
template <typename Store>
auto x_arrays(Store& p) {
    using Value = std::remove_reference_t<decltype(p.x[0])>;
    return MotionArraysOf<Value>{p.x.data(),  p.vx.data(), p.ax.data(),
                                 p.x3.data(), p.x4.data(), p.x5.data()};
}
template <typename Store>
auto y_arrays(Store& p) {
    using Value = std::remove_reference_t<decltype(p.y[0])>;
    return MotionArraysOf<Value>{p.y.data(),  p.vy.data(), p.ay.data(),
                                 p.y3.data(), p.y4.data(), p.y5.data()};
}
SpinArrays spin_arrays(Particles& p) {
    return {p.angle.data(), p.omega.data(), p.alpha.data(), p.angle3.data()};
}
}  // namespace

void GearIntegrator::predict_range(Particles& p, std::size_t b, std::size_t e) const {
    predict_loop(b, e, taylor_, x_arrays(p));
    predict_loop(b, e, taylor_, y_arrays(p));
    predict_loop(b, e, taylor_, spin_arrays(p));
}

void GearIntegrator::correct_range(Particles& p, std::size_t b, std::size_t e) const {
    correct_loop(b, e, position_, p.fx.data(), p.inv_mass.data(), x_arrays(p));
    correct_loop(b, e, position_, p.fy.data(), p.inv_mass.data(), y_arrays(p));
    correct_loop(b, e, rotation_, p.torque.data(), p.inv_inertia.data(), spin_arrays(p));
}

void GearIntegrator::forecast_range(const Particles& p, std::size_t b, std::size_t e,
                                    double* next_x, double* next_y) const {
    forecast_loop(b, e, taylor_, x_arrays(p), next_x);
    forecast_loop(b, e, taylor_, y_arrays(p), next_y);
}

void GearIntegrator::correct_and_predict_range(Particles& p, std::size_t b, std::size_t e) const {
    correct_predict_loop(b, e, taylor_, position_, p.fx.data(), p.inv_mass.data(), x_arrays(p));
    correct_predict_loop(b, e, taylor_, position_, p.fy.data(), p.inv_mass.data(), y_arrays(p));
    correct_predict_loop(b, e, taylor_, rotation_, p.torque.data(), p.inv_inertia.data(),
                         spin_arrays(p));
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
