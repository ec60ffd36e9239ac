// The parts a contact law is composed of (docs/model.md, "Contact laws beside the
// paper's" and "Contact history"), each against its equations written out here: the
// linear normal part and its restitution/contact-time parameters (N2, N3), the
// Cundall-Strack spring (T2, H2-H4), the rolling spring (R1, R2), and the one pair kernel
// that applies them to the store (engine/pair_kernel.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "engine/pair_kernel.hpp"
#include "physics/contact_law.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kPi = std::numbers::pi;

TEST(LinearNormal, RestitutionAndContactTimeGiveTheOscillatorOfN3) {
    // From (e, t_c): omega_0^2 = k_m, zeta = gamma/(2 omega_0); N3 must give them back.
    for (double e : {0.1, 0.5, 0.9, 0.999}) {
        for (double t_c : {1e-5, 2e-4}) {
            const LinearFromRestitution p = linear_from_restitution(e, t_c);
            const double omega0 = std::sqrt(p.k_m);
            const double zeta = p.gamma_n / (2.0 * omega0);
            const double omega_d = omega0 * std::sqrt(1.0 - zeta * zeta);
            EXPECT_NEAR(std::exp(-kPi * zeta / std::sqrt(1.0 - zeta * zeta)), e, 1e-12);
            EXPECT_NEAR(kPi / omega_d, t_c, 1e-12 * t_c);
        }
    }
    // e = 1: undamped, t_c = pi sqrt(m/k).
    const LinearFromRestitution elastic = linear_from_restitution(1.0, 1e-4);
    EXPECT_EQ(elastic.gamma_n, 0.0);
    EXPECT_NEAR(kPi / std::sqrt(elastic.k_m), 1e-4, 1e-16);
}

TEST(LinearNormal, StiffnessScalesWithTheEffectiveMassWhenTimed) {
    const LinearNormal fixed{2e3, 0.0}, timed{0.0, 1e9};
    EXPECT_DOUBLE_EQ(fixed.elastic(1e-4, 7.0), 0.2);
    EXPECT_DOUBLE_EQ(fixed.stiffness(1e-4, 7.0), 2e3);
    EXPECT_DOUBLE_EQ(timed.elastic(1e-4, 2e-6), 1e9 * 2e-6 * 1e-4);
    EXPECT_DOUBLE_EQ(timed.stiffness(3e-4, 2e-6), 2e3);
    const HertzNormal hertz{1e5};
    EXPECT_DOUBLE_EQ(hertz.stiffness(4e-6, 1.0), 1.5 * 1e5 * 2e-3);  // dF/dxi of k xi^1.5
}

TEST(SpringCoulomb, SticksElasticallyThenSlidesAtTheCapWithTheSpringTruncated) {
    // A contact slipping at constant v_t with constant F_N: the spring grows by v_t dt
    // per evaluation (H2), F = -k_t s - gamma m v_t (T2) until that exceeds mu F_N; from
    // then on F = -mu F_N sign(v_t) and s = -(F + gamma m v_t)/k_t (H3).
    const double k_n = 1e4, xi = 1e-4, m = 1e-5, v_t = 1.0, dt = 1e-5, gamma = 100.0;
    const double mu = 0.5, kappa = 2.0 / 7.0;
    const auto law =
        ComposedLaw<LinearNormal, SpringCoulomb, NoRolling>{LinearNormal{k_n, 0.0},
                                                            NormalDashpot{0.0},
                                                            SpringCoulomb{gamma, mu, kappa},
                                                            NoRolling{},
                                                            false,
                                                            false,
                                                            dt};
    const ContactFrame c{xi, 0.0, v_t, m};
    const double k_t = kappa * k_n, cap = mu * k_n * xi;
    double s = 0.0, roll = 0.0;
    int stuck = 0, slid = 0;
    for (int n = 1; n <= 100; ++n) {
        const double before = s;
        const ContactForces f = law.forces(c, 0.0, s, roll);
        const double trial = -k_t * (before + v_t * dt) - gamma * m * v_t;
        if (std::fabs(trial) <= cap) {
            ++stuck;
            EXPECT_DOUBLE_EQ(s, before + v_t * dt);
            EXPECT_DOUBLE_EQ(f.tangential, trial);
        } else {
            ++slid;
            EXPECT_DOUBLE_EQ(f.tangential, -cap);
            EXPECT_NEAR(-k_t * s - gamma * m * v_t, -cap, 1e-15 * cap);
        }
        EXPECT_DOUBLE_EQ(f.normal, k_n * xi);
        EXPECT_EQ(roll, 0.0) << "no rolling part: psi untouched";
    }
    EXPECT_GT(stuck, 10);
    EXPECT_GT(slid, 10);
    // Reversing the slip unloads the spring elastically from the cap.
    const ContactFrame back{xi, 0.0, -v_t, m};
    const double at_cap = s;
    const ContactForces f = law.forces(back, 0.0, s, roll);
    EXPECT_DOUBLE_EQ(s, at_cap - v_t * dt);
    EXPECT_DOUBLE_EQ(f.tangential, -k_t * s + gamma * m * v_t);
    EXPECT_LT(std::fabs(f.tangential), cap);
}

TEST(SpringCoulomb, HertzGivesMindlinsStiffness) {
    // k_t = kappa (3/2) k_N xi^(1/2): the first evaluation of a fresh contact.
    const double k_n = 1e5, xi = 4e-6, v_t = 0.01, dt = 1e-6, kappa = 0.8;
    const auto law =
        ComposedLaw<HertzNormal, SpringCoulomb, NoRolling>{HertzNormal{k_n},
                                                           NormalDashpot{0.0},
                                                           SpringCoulomb{0.0, 10.0, kappa},
                                                           NoRolling{},
                                                           false,
                                                           false,
                                                           dt};
    double s = 0.0, roll = 0.0;
    const ContactForces f = law.forces({xi, 0.0, v_t, 1e-5}, 0.0, s, roll);
    EXPECT_DOUBLE_EQ(s, v_t * dt);
    const double expected = -kappa * 1.5 * k_n * std::sqrt(xi) * v_t * dt;
    EXPECT_NEAR(f.tangential, expected, 1e-12 * std::fabs(expected));
}

TEST(SpringCoulomb, ReadsWithoutAdvancingWhenTheStepIsZero) {
    // H1: a system's initial evaluation (dt = 0) reads the spring and leaves it.
    const auto law =
        ComposedLaw<LinearNormal, SpringCoulomb, NoRolling>{LinearNormal{1e4, 0.0},
                                                            NormalDashpot{0.0},
                                                            SpringCoulomb{0.0, 0.5, 0.3},
                                                            NoRolling{},
                                                            false,
                                                            false,
                                                            0.0};
    double s = 2e-7, roll = 0.0;
    const ContactForces f = law.forces({1e-4, 0.0, 3.0, 1e-5}, 0.0, s, roll);
    EXPECT_EQ(s, 2e-7);
    EXPECT_DOUBLE_EQ(f.tangential, -0.3 * 1e4 * 2e-7);
}

TEST(SpringCoulombRolling, OpposesRelativeRollingAndIsCapped) {
    // R1: psi grows by v_r dt; F_r = -k_r psi - gamma m v_r, capped at mu_r |F_N|; R2:
    // torque R_eff F_r on i, the opposite on j.
    const double k_n = 1e4, xi = 1e-4, m = 1e-5, dt = 1e-5;
    const auto law = ComposedLaw<LinearNormal, ViscousCoulomb, SpringCoulombRolling>{
        LinearNormal{k_n, 0.0},
        NormalDashpot{0.0},
        ViscousCoulomb{0.0, 0.5},
        SpringCoulombRolling{500.0, 10.0, 0.02},
        false,
        false,
        dt};
    const double r_eff = 0.005, w_rel = 40.0, v_r = r_eff * w_rel;
    const PairFrame pf{{xi, 0.0, 0.0, m}, 1.0, 0.0, 0.01, 0.01};
    double s = 0.0, psi = 0.0;
    const PairPush first = contact_push(law, pf, r_eff, v_r, s, psi);
    EXPECT_DOUBLE_EQ(psi, v_r * dt);
    const double f_r = -500.0 * psi - 10.0 * m * v_r;
    EXPECT_DOUBLE_EQ(first.torque_i, r_eff * f_r);
    EXPECT_DOUBLE_EQ(first.torque_j, -r_eff * f_r);
    EXPECT_LT(first.torque_i * w_rel, 0.0) << "the torque opposes i's rolling on j";
    EXPECT_EQ(first.fx, k_n * xi) << "rolling resistance moves no centre";
    EXPECT_EQ(first.fy, 0.0);
    for (int n = 0; n < 1000; ++n) contact_push(law, pf, r_eff, v_r, s, psi);
    const PairPush capped = contact_push(law, pf, r_eff, v_r, s, psi);
    EXPECT_DOUBLE_EQ(capped.torque_i, -r_eff * 0.02 * k_n * xi);
}

TEST(PaperLaw, CompositionIsThePapersFormulaBitForBit) {
    // The default composition evaluates docs/model.md's formula with the same operations.
    Random rng(21);
    const ContactLaw law;
    for (int n = 0; n < 10000; ++n) {
        const ContactFrame c{rng.uniform(0.0, 1e-3), rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0),
                             rng.uniform(1e-7, 1e-5)};
        double s = 0.0, roll = 0.0;
        const ContactForces f = paper_law(law).forces(c, 0.0, s, roll);
        const double fn =
            law.k_n * c.overlap * std::sqrt(c.overlap) + -law.gamma_n * c.m_eff * c.normal_speed;
        const double fs = -std::copysign(
            std::min(law.gamma_s * c.m_eff * std::fabs(c.slip_speed), law.mu * std::fabs(fn)),
            c.slip_speed);
        ASSERT_EQ(f.normal, fn);
        ASSERT_EQ(f.tangential, fs);
        ASSERT_EQ(s, 0.0);
    }
}

TEST(WithContactLaw, OneSwitchPicksEveryComposition) {
    int calls = 0;
    for (NormalModel normal : {NormalModel::Hertz, NormalModel::Linear}) {
        for (TangentialModel tangential :
             {TangentialModel::ViscousCoulomb, TangentialModel::SpringCoulomb}) {
            for (RollingModel rolling : {RollingModel::None, RollingModel::SpringCoulomb}) {
                ContactLaw law;
                law.normal_model = normal;
                law.tangential_model = tangential;
                law.rolling_model = rolling;
                with_contact_law(law, 1e-5, [&](const auto& composed) {
                    using Law = std::decay_t<decltype(composed)>;
                    ++calls;
                    EXPECT_EQ(Law::kHistory, law.has_history());
                    EXPECT_EQ(Law::kRolling, rolling != RollingModel::None);
                    EXPECT_EQ((std::is_same_v<decltype(composed.normal), LinearNormal>),
                              normal == NormalModel::Linear);
                    EXPECT_EQ(composed.dt_s, 1e-5);
                });
            }
        }
    }
    EXPECT_EQ(calls, 8);
}

/// The kernel on a hand-built pair: (i, j) and (j, i) are one contact.
TEST(PairKernel, ExchangingThePartnersKeepsTheSpringAndReversesPsi) {
    // H4: s is unchanged when i and j are exchanged (n, t and v_i - v_j all reverse),
    // psi changes sign (w_i - w_j does); the forces are opposite, the torques swap.
    ContactLaw law;
    law.tangential_model = TangentialModel::SpringCoulomb;
    law.rolling_model = RollingModel::SpringCoulomb;
    law.k_roll = 100.0;
    law.mu_roll = 0.1;
    law.gamma_s = 0.0;
    const Particles p = make_particles(
        {{.x = 0.1, .y = 0.02, .vx = 0.03, .vy = -0.2, .omega = 5.0},
         {.x = 0.1 + 0.0199, .y = 0.0215, .vx = -0.01, .vy = 0.1, .omega = -2.0, .radius = 0.011}});
    with_contact_law(law, 1e-5, [&](const auto& composed) {
        using Law = std::decay_t<decltype(composed)>;
        const PairKernel<Law> kernel(composed, p);
        ContactMemory ij{2e-7, 3e-7}, ji{2e-7, -3e-7};
        PairPush a, b;
        ASSERT_TRUE(kernel.template push<Partner::Grain>(0, 1, &ij, a));
        ASSERT_TRUE(kernel.template push<Partner::Grain>(1, 0, &ji, b));
        EXPECT_NEAR(ij.spring_m, ji.spring_m, 1e-22);
        EXPECT_NEAR(ij.roll_m, -ji.roll_m, 1e-22);
        EXPECT_NEAR(a.fx, -b.fx, 1e-12 * std::fabs(a.fx));
        EXPECT_NEAR(a.fy, -b.fy, 1e-12 * std::fabs(a.fx));
        EXPECT_NEAR(a.torque_i, b.torque_j, 1e-12 * std::fabs(a.torque_i));
        EXPECT_NEAR(a.torque_j, b.torque_i, 1e-12 * std::fabs(a.torque_j));
    });
}

TEST(PairKernel, APairApartForgetsItsHistory) {
    ContactLaw law;
    law.tangential_model = TangentialModel::SpringCoulomb;
    const Particles p = make_particles({{.x = 0.1, .y = 0.02}, {.x = 0.1205, .y = 0.02}});
    with_contact_law(law, 1e-5, [&](const auto& composed) {
        using Law = std::decay_t<decltype(composed)>;
        const PairKernel<Law> kernel(composed, p);
        ContactMemory m{1e-6, 2e-6};
        PairPush out;
        EXPECT_FALSE(kernel.template push<Partner::Grain>(0, 1, &m, out));
        EXPECT_TRUE(m.is_zero());
    });
}

TEST(PairKernel, FlatWallsKeepOneHistoryPerWallAndGrainId) {
    // Grain id 1 (store index 0) touches the lower wall only: entries 2 and 3 of the
    // flat-wall history are its; the lower one advances, the upper one is reset.
    ContactLaw law;
    law.tangential_model = TangentialModel::SpringCoulomb;
    Particles p = make_particles({{.x = 0.1, .y = 0.0099, .vx = 0.2}, {.x = 0.3, .y = 0.025}});
    p.id[0] = 1;
    p.id[1] = 0;
    std::vector<ContactMemory> history(4, ContactMemory{5e-7, 0.0});
    with_contact_law(law, 1e-5, [&](const auto& composed) {
        using Law = std::decay_t<decltype(composed)>;
        const PairKernel<Law> kernel(composed, p);
        double fx = 0.0, fy = 0.0, torque = 0.0;
        kernel.flat_walls(0, 0.0, 0.05, kernel.flat_entries(history.data(), 0), fx, fy, torque);
        // Lower wall: n = (0, 1), t = (-1, 0), v_t = -v_x - r w = -0.2.
        EXPECT_DOUBLE_EQ(history[2].spring_m, 5e-7 - 0.2 * 1e-5);
        EXPECT_TRUE(history[3].is_zero()) << "the upper wall is apart";
        EXPECT_EQ(history[0], (ContactMemory{5e-7, 0.0})) << "grain id 0 untouched";
        EXPECT_GT(fy, 0.0);
        EXPECT_LT(fx, 0.0) << "the spring pulls the sliding grain back";
    });
}

}  // namespace
}  // namespace granpipe::test
