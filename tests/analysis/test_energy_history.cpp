// Transition detector, autocorrelation errors and velocity-profile flatness.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/autocorrelation.hpp"
#include "analysis/transition.hpp"
#include "analysis/velocity_profile.hpp"
#include "core/random.hpp"

namespace ga = granpipe::analysis;

TEST(Transition, FreeFallThenPlateau) {
    // Free fall E = 1/2 M (g t)^2 until t = 3.5 s, then a smooth brake to a noisy plateau.
    const double M = 2.0, g = 9.81, dt_sample = 0.01;
    granpipe::Random rng(31);
    std::vector<std::int64_t> step;
    std::vector<double> t, ek, er;
    for (int i = 0; i <= 1000; ++i) {
        const double ti = i * dt_sample;
        const double eff = 0.5 * M * g * g * ti * ti;
        const double e_dep = 0.5 * M * g * g * 3.5 * 3.5;
        const double plateau = 0.3 * e_dep;
        double e = ti < 3.5 ? eff : plateau + (e_dep - plateau) * std::exp(-(ti - 3.5) / 0.2);
        if (ti >= 3.5) e *= 1.0 + 0.02 * rng.normal();
        step.push_back(100 * i);
        t.push_back(ti);
        ek.push_back(e);
        er.push_back(0.01 * e);
    }
    ga::TransitionParams p;
    p.total_mass_kg = M;
    p.gravity_m_s2 = g;
    const auto tr = ga::detect_transition(step, t, ek, er, p);
    ASSERT_TRUE(tr.departed);
    EXPECT_NEAR(tr.departure_time_s, 3.5, 0.05);
    EXPECT_NEAR(tr.peak_time_s, 3.5, 0.05);
    ASSERT_TRUE(tr.has_plateau);
    const double plateau = 0.3 * 0.5 * M * g * g * 3.5 * 3.5;
    EXPECT_NEAR(tr.plateau_e_kin.mean, plateau, 4.0 * tr.plateau_e_kin.standard_error + 1e-9);
    EXPECT_NEAR(tr.plateau_e_kin.relative_fluctuation, 0.02, 0.004);
    EXPECT_NEAR(tr.plateau_rot_over_kin.mean, 0.01, 1e-12);
    const nlohmann::json j = tr;
    EXPECT_TRUE(j["departed"].get<bool>());
}

TEST(Transition, PureFreeFallNeverDeparts) {
    std::vector<std::int64_t> step;
    std::vector<double> t, ek;
    for (int i = 0; i < 100; ++i) {
        step.push_back(i);
        t.push_back(0.01 * i);
        ek.push_back(0.5 * 9.81 * 9.81 * t.back() * t.back());
    }
    ga::TransitionParams p;
    p.total_mass_kg = 1.0;
    EXPECT_FALSE(ga::detect_transition(step, t, ek, {}, p).departed);
}

TEST(Transition, FirstContactIsTheFirstChangeOfTheTransverseEnergy) {
    const std::vector<std::int64_t> step{0, 100, 200, 300, 400};
    const double e0 = 1.234567e-7;
    EXPECT_EQ(ga::first_contact_step(step, std::vector<double>{e0, e0, e0, e0 * 0.97, e0 * 0.9}),
              300);
    EXPECT_EQ(ga::first_contact_step(step, std::vector<double>{e0, e0, e0, e0, e0}), -1);
    // Round-off below the tolerance is no contact.
    EXPECT_EQ(ga::first_contact_step(step, std::vector<double>{e0, e0 * (1 + 1e-13), e0, e0, e0}),
              -1);
}

TEST(Autocorrelation, Ar1TauAndStandardError) {
    // AR(1) x_t = r x_{t-1} + e: tau_int = (1 + r) / (2 (1 - r)).
    const double r = 0.8;
    granpipe::Random rng(32);
    std::vector<double> x(200000);
    double v = 0.0;
    for (double& xi : x) xi = v = r * v + rng.normal();
    const auto s = ga::series_statistics(x);
    EXPECT_NEAR(s.tau_int_samples, (1 + r) / (2 * (1 - r)), 0.5);
    EXPECT_NEAR(s.blocking_standard_error / s.standard_error, 1.0, 0.25);
}

TEST(VelocityProfile, PlugFlowFlatPoiseuilleNot) {
    granpipe::Random rng(33);
    std::vector<double> y, flat, para;
    for (int i = 0; i < 20000; ++i) {
        const double yi = rng.uniform(0.0, 0.01);
        const double s = (yi - 0.005) / 0.005;
        y.push_back(yi);
        flat.push_back(-1.0 + 0.05 * rng.normal());
        para.push_back(-1.0 * (1.0 - s * s) + 0.05 * rng.normal());
    }
    ga::VelocityProfileParams p;
    p.y_max_m = 0.01;
    const auto f = ga::velocity_profile(y, flat, p);
    EXPECT_TRUE(f.flat);
    EXPECT_LT(f.flatness, 0.05);
    const auto q = ga::velocity_profile(y, para, p);
    EXPECT_FALSE(q.flat);
    EXPECT_NEAR(q.c, 1.0, 5.0 * q.c_error + 0.02);
    EXPECT_NEAR(q.a, -1.0, 0.02);
}
