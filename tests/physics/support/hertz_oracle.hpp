// Independent fine integration of the normal two-body problem (docs/model.md, contact law):
//   m_in xi'' = -F_N,  F_N = k xi^1.5 + gamma m_eff xi'   (xi' = -v_n)
// m_in is the inertial mass of the relative motion (m_eff for two grains, m_grain for a
// grain hitting an immovable wall grain); m_eff is the mass in the dashpot, which for a
// wall grain with WallMass::Density differs from m_in.
// optionally with F_N clamped at >= 0, from xi = 0, xi' = v > 0 until xi returns to 0.
// Classical RK4 with a tiny fixed step; the exit is found by cubic Hermite interpolation
// inside the last step.
#pragma once

#include <algorithm>
#include <cmath>

namespace granpipe::test {

/// Elastic Hertz contact duration t_c = 3.218065 (m_eff^2/(k^2 v))^(1/5) (LITERATURE.md).
inline double hertz_duration(double m_eff, double k, double v) {
    return 3.218065 * std::pow(m_eff * m_eff / (k * k * v), 0.2);
}

/// beta = gamma (m_eff/k)^(2/5) v^(-1/5) (LITERATURE.md).
inline double restitution_beta(double gamma, double m_eff, double k, double v) {
    return gamma * std::pow(m_eff / k, 0.4) * std::pow(v, -0.2);
}

struct HertzCollision {
    double duration;     ///< s
    double restitution;  ///< exit speed / impact speed
};

inline HertzCollision integrate_hertz_collision(double m_in, double m_eff, double k, double gamma,
                                                double v, bool clamp, int steps_per_tc = 200000) {
    const double h = hertz_duration(m_in, k, v) / steps_per_tc;
    auto accel = [&](double xi, double xidot) {
        const double pos = std::max(xi, 0.0);
        double fn = k * pos * std::sqrt(pos) + gamma * m_eff * xidot;
        if (clamp) fn = std::max(fn, 0.0);
        return -fn / m_in;
    };
    double xi = 0.0, u = v, t = 0.0;
    for (long n = 0; n < 100L * steps_per_tc; ++n) {
        const double k1x = u, k1u = accel(xi, u);
        const double k2x = u + 0.5 * h * k1u, k2u = accel(xi + 0.5 * h * k1x, u + 0.5 * h * k1u);
        const double k3x = u + 0.5 * h * k2u, k3u = accel(xi + 0.5 * h * k2x, u + 0.5 * h * k2u);
        const double k4x = u + h * k3u, k4u = accel(xi + h * k3x, u + h * k3u);
        const double xi_new = xi + h / 6.0 * (k1x + 2 * k2x + 2 * k3x + k4x);
        const double u_new = u + h / 6.0 * (k1u + 2 * k2u + 2 * k3u + k4u);
        if (n > 0 && xi_new <= 0.0) {
            // Root of the cubic Hermite interpolant of xi over the step, by bisection.
            auto hermite = [&](double s) {
                const double s2 = s * s, s3 = s2 * s;
                return (2 * s3 - 3 * s2 + 1) * xi + (s3 - 2 * s2 + s) * h * u +
                       (-2 * s3 + 3 * s2) * xi_new + (s3 - s2) * h * u_new;
            };
            double lo = 0.0, hi = 1.0;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                (hermite(mid) > 0.0 ? lo : hi) = mid;
            }
            const double s = 0.5 * (lo + hi);
            const double u_exit = u + s * (u_new - u);  // the step is tiny: linear is enough
            return {t + s * h, -u_exit / v};
        }
        xi = xi_new;
        u = u_new;
        t += h;
    }
    return {t, 0.0};
}

}  // namespace granpipe::test
