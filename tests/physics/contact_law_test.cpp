// The paper's contact law of docs/model.md, sign by sign: the pure functions of physics/ on
// random frames, and the force loop (engine/force_field) on hand-built pairs whose forces
// and torques are computed here by hand from docs/model.md's formulas.
#include "physics/contact_law.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/random.hpp"
#include "engine/simulation.hpp"
#include "physics/pair_geometry.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

constexpr double kR = 0.01;

ContactLaw law_default() {
    return ContactLaw{};
}

/// The paper's law (no history) on one frame.
ContactForces paper_forces(const ContactFrame& c, const ContactLaw& law) {
    double spring = 0.0, roll = 0.0;
    return paper_law(law).forces(c, 0.0, spring, roll);
}

TEST(ContactLaw, TangentialForceIsCoulombBoundedAndOpposesSlip) {
    Random rng(7);
    const ContactLaw law = law_default();
    int capped = 0, viscous = 0;
    for (int n = 0; n < 100000; ++n) {
        const ContactFrame c{rng.uniform(0.0, 1e-3), rng.uniform(-2.0, 2.0),
                             rng.uniform(-2.0, 2.0) * std::pow(10.0, rng.uniform(-6.0, 0.0)),
                             rng.uniform(1e-7, 1e-5)};
        ContactLaw l = law;
        l.clamp_normal = (n % 2) == 0;
        const ContactForces f = paper_forces(c, l);
        ASSERT_LE(std::fabs(f.tangential), l.mu * std::fabs(f.normal) * (1 + 1e-15));
        ASSERT_LE(f.tangential * c.slip_speed, 0.0);
        const double viscous_value = l.gamma_s * c.m_eff * std::fabs(c.slip_speed);
        const double cap = l.mu * std::fabs(f.normal);
        ASSERT_DOUBLE_EQ(std::fabs(f.tangential), std::min(viscous_value, cap));
        (viscous_value < cap ? viscous : capped)++;
        const double fn = l.k_n * std::pow(c.overlap, 1.5) - l.gamma_n * c.m_eff * c.normal_speed;
        ASSERT_NEAR(f.normal, l.clamp_normal ? std::max(fn, 0.0) : fn,
                    1e-12 * (std::fabs(fn) + 1e-9));
    }
    EXPECT_GT(capped, 500);
    EXPECT_GT(viscous, 500);
}

TEST(ContactLaw, CartesianForcesOnRandomFramesObeyTheBound) {
    // Through pair_frame and to_cartesian: |F.t| <= mu |F.n| and F.t opposes the slip.
    Random rng(11);
    const ContactLaw law = law_default();
    for (int n = 0; n < 20000; ++n) {
        const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
        const double ri = rng.uniform(0.7, 1.3) * kR, rj = rng.uniform(0.3, 1.3) * kR;
        const double dist = (ri + rj) * (1.0 - rng.uniform(1e-5, 1e-2));
        const DiscState j{0.1, 0.02, rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(-50, 50),
                          rj};
        const DiscState i{j.x + dist * std::cos(phi), j.y + dist * std::sin(phi),
                          rng.uniform(-1, 1),         rng.uniform(-1, 1),
                          rng.uniform(-50, 50),       ri};
        const double dx = i.x - j.x, dy = i.y - j.y;
        const PairFrame pf = pair_frame(i, j, dx, dy, dx * dx + dy * dy, 1e-6, n % 2 == 0);
        const ContactForces cf = paper_forces(pf.frame, law);
        const CartesianForce f = to_cartesian(cf, pf.nx, pf.ny);
        const double fn = f.fx * pf.nx + f.fy * pf.ny, ft = -f.fx * pf.ny + f.fy * pf.nx;
        ASSERT_NEAR(fn, cf.normal, 1e-12 * std::fabs(cf.normal) + 1e-300);
        ASSERT_LE(std::fabs(ft), law.mu * std::fabs(fn) * (1 + 1e-12));
        // Slip by hand: (v_i - v_j).t - (a_i w_i + a_j w_j), t = (-n_y, n_x).
        const double arm_i = n % 2 == 0 ? ri - 0.5 * pf.frame.overlap : ri;
        const double arm_j = n % 2 == 0 ? rj - 0.5 * pf.frame.overlap : rj;
        const double slip =
            -(i.vx - j.vx) * pf.ny + (i.vy - j.vy) * pf.nx - (arm_i * i.omega + arm_j * j.omega);
        ASSERT_NEAR(pf.frame.slip_speed, slip, 1e-12 * (std::fabs(slip) + 1.0));
        ASSERT_LE(ft * slip, 0.0);
        ASSERT_NEAR(pf.frame.overlap, ri + rj - dist, 1e-15);
    }
}

/// Forces on two grains placed by hand, evaluated by the engine's force loop.
struct PairResult {
    double fx_i, fy_i, tq_i, fx_j, fy_j, tq_j;
};

PairResult evaluate(const GrainSpec& gi, const GrainSpec& gj, const ContactLaw& law) {
    SimulationParams params = bare_params(1e-6, 1.0);
    params.forces.law = law;
    Simulation sim(make_particles({gi, gj}), params);
    const Particles& p = sim.particles();
    const std::size_t i = index_of(p, 0), j = index_of(p, 1);
    return {p.fx[i], p.fy[i], p.torque[i], p.fx[j], p.fy[j], p.torque[j]};
}

TEST(ContactLaw, HandComputedContactPinsEverySign) {
    // Grain i to the right of j (n = (1, 0), t = (0, 1)), i moving up at u, no spin.
    // docs/model.md: v_n = 0, v_t = u, F_N = k xi^1.5, F_S = -min(gamma_S m_eff u, mu F_N).
    const double xi = 1e-4, u = 0.2;
    const ContactLaw law = law_default();
    const GrainSpec j{.x = 0.5, .y = 0.025};
    const GrainSpec i{.x = 0.5 + 2 * kR - xi, .y = 0.025, .vy = u};
    const PairResult r = evaluate(i, j, law);
    const double m_eff = 0.5 * sphere_mass(kR);
    const double overlap = 2 * kR - (i.x - j.x);  // the overlap the engine sees, to round-off
    const double fn = law.k_n * std::pow(overlap, 1.5);
    const double fs = -std::min(law.gamma_s * m_eff * u, law.mu * fn);
    ASSERT_GT(fn, 0.0);
    ASSERT_LT(fs, 0.0);
    const double tol = 1e-10 * fn;
    // On i: F_N n + F_S t = (F_N, F_S): pushed right, dragged down (against its motion).
    EXPECT_NEAR(r.fx_i, fn, tol);
    EXPECT_NEAR(r.fy_i, fs, tol);
    EXPECT_LT(r.fy_i, 0.0);
    // On j: the opposite: pushed left, dragged up.
    EXPECT_NEAR(r.fx_j, -fn, tol);
    EXPECT_NEAR(r.fy_j, -fs, tol);
    EXPECT_GT(r.fy_j, 0.0);
    // Torques -r F_S on both, counter-clockwise: i's left side is dragged down and
    // j's right side up, so both spin counter-clockwise.
    EXPECT_NEAR(r.tq_i, -kR * fs, tol * kR);
    EXPECT_NEAR(r.tq_j, -kR * fs, tol * kR);
    EXPECT_GT(r.tq_i, 0.0);
    EXPECT_GT(r.tq_j, 0.0);
}

TEST(ContactLaw, ApproachingPairFeelsTheDashpotAndSpinEntersTheSlip) {
    // i right of j, approaching (v_n < 0): F_N = k xi^1.5 - gamma m_eff v_n > k xi^1.5.
    // j spinning counter-clockwise at w: its right surface moves up at r w, so the slip of
    // i relative to j is v_t = -(r_j w) and friction on i points up (+t).
    const double xi = 1e-4, vn = -0.3, w = 20.0;
    ContactLaw law = law_default();
    law.gamma_s = 1.0;  // keep friction viscous (below the Coulomb cap) to check its value
    const GrainSpec j{.x = 0.5, .y = 0.025, .omega = w};
    const GrainSpec i{.x = 0.5 + 2 * kR - xi, .y = 0.025, .vx = vn};
    const PairResult r = evaluate(i, j, law);
    const double m_eff = 0.5 * sphere_mass(kR);
    const double overlap = 2 * kR - (i.x - j.x);
    const double fn = law.k_n * std::pow(overlap, 1.5) - law.gamma_n * m_eff * vn;
    const double vt = -kR * w;
    const double fs = -law.gamma_s * m_eff * vt;
    ASSERT_LT(std::fabs(fs), law.mu * fn);
    EXPECT_NEAR(r.fx_i, fn, 1e-10 * fn);
    EXPECT_NEAR(r.fy_i, fs, 1e-10 * std::fabs(fs));
    EXPECT_GT(r.fy_i, 0.0);
    EXPECT_NEAR(r.tq_i, -kR * fs, 1e-10 * kR * std::fabs(fs));
    EXPECT_NEAR(r.tq_j, -kR * fs, 1e-10 * kR * std::fabs(fs));
    EXPECT_LT(r.tq_j, 0.0) << "friction brakes j's spin";
}

TEST(ContactLaw, MeshedGearsDoNotSlip) {
    // r_i w_i = -r_j w_j and no relative translation: v_t = 0, so no tangential force
    // and no torque (docs/model.md). Radii 0.01 and 0.02, spins 2 and -1: exactly meshed.
    for (double phi : {0.0, 0.7, 2.1, 4.0}) {
        const double ri = 0.01, rj = 0.02, dist = ri + rj - 2e-4;
        const GrainSpec j{.x = 0.5, .y = 0.03, .vx = 0.1, .vy = -0.05, .omega = -1.0, .radius = rj};
        const GrainSpec i{.x = 0.5 + dist * std::cos(phi),
                          .y = 0.03 + dist * std::sin(phi),
                          .vx = 0.1,
                          .vy = -0.05,
                          .omega = 2.0,
                          .radius = ri};
        const PairResult r = evaluate(i, j, law_default());
        const double fn = std::hypot(r.fx_i, r.fy_i);
        ASSERT_GT(fn, 0.0);
        EXPECT_LT(std::fabs(r.tq_i), 1e-12 * fn * ri);
        EXPECT_LT(std::fabs(r.tq_j), 1e-12 * fn * rj);
        // The force is purely normal: parallel to d = x_i - x_j.
        EXPECT_LT(std::fabs(r.fx_i * std::sin(phi) - r.fy_i * std::cos(phi)), 1e-9 * fn);
    }
    // Spinning the same way, they slip by r_i w_i + r_j w_j and do feel friction.
    const GrainSpec j{.x = 0.5, .y = 0.03, .omega = 1.0, .radius = 0.02};
    const GrainSpec i{.x = 0.5 + 0.0298, .y = 0.03, .omega = 2.0, .radius = 0.01};
    const PairResult r = evaluate(i, j, law_default());
    EXPECT_GT(std::fabs(r.tq_i), 0.0);
    EXPECT_GT(r.tq_i * r.tq_j, 0.0) << "both torques have the same sign";
}

TEST(ContactLaw, MeshedGearsWithContactPointArm) {
    // With the contact-point arm the no-slip condition is a_i w_i = -a_j w_j, a = r - xi/2.
    ContactLaw law = law_default();
    law.contact_point_arm = true;
    const double ri = 0.01, rj = 0.02, xi = 2e-4, wi = 3.0;
    const double ai = ri - 0.5 * xi, aj = rj - 0.5 * xi;
    const GrainSpec j{.x = 0.5, .y = 0.03, .omega = -wi * ai / aj, .radius = rj};
    const GrainSpec i{.x = 0.5 + ri + rj - xi, .y = 0.03, .omega = wi, .radius = ri};
    const PairResult r = evaluate(i, j, law);
    EXPECT_LT(std::fabs(r.tq_i), 1e-9 * std::fabs(r.fx_i) * ri);
    EXPECT_LT(std::fabs(r.fy_i), 1e-9 * std::fabs(r.fx_i));
}

TEST(ContactLaw, NewtonsThirdLawAndTorqueRatio) {
    Random rng(3);
    for (int n = 0; n < 200; ++n) {
        const double ri = rng.uniform(0.7, 1.3) * kR, rj = rng.uniform(0.7, 1.3) * kR;
        const double phi = rng.uniform(0.0, 2.0 * std::numbers::pi);
        const double dist = (ri + rj) * (1.0 - rng.uniform(1e-4, 1e-2));
        const GrainSpec j{.x = 0.5,
                          .y = 0.03,
                          .vx = rng.uniform(-1, 1),
                          .vy = rng.uniform(-1, 1),
                          .omega = rng.uniform(-100, 100),
                          .radius = rj};
        const GrainSpec i{.x = 0.5 + dist * std::cos(phi),
                          .y = 0.03 + dist * std::sin(phi),
                          .vx = rng.uniform(-1, 1),
                          .vy = rng.uniform(-1, 1),
                          .omega = rng.uniform(-100, 100),
                          .radius = ri};
        ContactLaw law = law_default();
        law.contact_point_arm = n % 2 == 1;
        const PairResult r = evaluate(i, j, law);
        EXPECT_EQ(r.fx_i, -r.fx_j);
        EXPECT_EQ(r.fy_i, -r.fy_j);
        // Torques -a_i F_S and -a_j F_S: same sign, ratio a_i / a_j.
        if (r.tq_j != 0.0) {
            const double xi = ri + rj - dist;
            const double ratio =
                law.contact_point_arm ? (ri - 0.5 * xi) / (rj - 0.5 * xi) : ri / rj;
            EXPECT_NEAR(r.tq_i / r.tq_j, ratio, 1e-6 * ratio);
        }
        // Angular momentum balance about the origin (contact-point arm: exact):
        // x_i x F_i + x_j x F_j + tau_i + tau_j = d x F_i + tau_i + tau_j.
        if (law.contact_point_arm) {
            const double dx = i.x - j.x, dy = i.y - j.y;
            const double total = dx * r.fy_i - dy * r.fx_i + r.tq_i + r.tq_j;
            EXPECT_NEAR(total, 0.0, 1e-9 * std::hypot(r.fx_i, r.fy_i) * (ri + rj));
        }
    }
}

TEST(ContactLaw, NoForceWithoutOverlapEvenWhenApproaching) {
    // Within the skin (listed) but not touching: no force at all, in particular no
    // dashpot pull -gamma m_eff v_n from an approaching pair.
    const GrainSpec j{.x = 0.5, .y = 0.025, .vx = 0.5, .omega = 10.0};
    for (double gap : {1e-9, 1e-6, 1e-4}) {
        const GrainSpec i{
            .x = 0.5 + 2 * kR + gap, .y = 0.025, .vx = -0.5, .vy = 0.3, .omega = -4.0};
        const PairResult r = evaluate(i, j, law_default());
        EXPECT_EQ(r.fx_i, 0.0);
        EXPECT_EQ(r.fy_i, 0.0);
        EXPECT_EQ(r.tq_i, 0.0);
        EXPECT_EQ(r.fx_j, 0.0);
        EXPECT_EQ(r.tq_j, 0.0);
    }
}

TEST(ContactLaw, ClampRemovesAttractionAtSeparation) {
    // A fast-separating shallow contact: F_N = k xi^1.5 - gamma m_eff v_n < 0 unclamped
    // (the paper's law pulls the grains together), 0 with the clamp, which then also
    // removes friction (the Coulomb cap mu |F_N| is 0).
    const double xi = 1e-7, vn = 1.0;
    const GrainSpec j{.x = 0.5, .y = 0.025, .omega = 30.0};
    const GrainSpec i{.x = 0.5 + 2 * kR - xi, .y = 0.025, .vx = vn};
    const double m_eff = 0.5 * sphere_mass(kR);
    ContactLaw law = law_default();
    const double overlap = 2 * kR - (i.x - j.x);
    const double fn = law.k_n * std::pow(overlap, 1.5) - law.gamma_n * m_eff * vn;
    ASSERT_LT(fn, 0.0);
    const PairResult open = evaluate(i, j, law);
    EXPECT_NEAR(open.fx_i, fn, 1e-6 * std::fabs(fn));
    EXPECT_NE(open.tq_i, 0.0) << "unclamped: the cap uses |F_N|";
    law.clamp_normal = true;
    const PairResult clamped = evaluate(i, j, law);
    EXPECT_EQ(clamped.fx_i, 0.0);
    EXPECT_EQ(clamped.fy_i, 0.0);
    EXPECT_EQ(clamped.tq_i, 0.0);
}

TEST(ContactLaw, WallGrainContactUsesTheSameLaw) {
    // A grain resting right of a wall grain, moving up: same signs as a grain pair with
    // m_eff = m_grain (infinite wall mass), and the wall grain feels nothing.
    const double xi = 1e-4, u = 0.2, rw = kR / 3.0;
    SimulationParams params = bare_params(1e-6, 1.0);
    Simulation sim(
        make_particles({{.x = 0.5 + kR + rw - xi, .y = 0.025, .vy = u}}, {{.x = 0.5, .y = 0.025}}),
        params);
    const Particles& p = sim.particles();
    const double overlap = kR + rw - (p.x[0] - 0.5);
    const double fn = 1e5 * std::pow(overlap, 1.5);
    const double fs = -std::min(3e3 * sphere_mass(kR) * u, 0.5 * fn);
    EXPECT_NEAR(p.fx[0], fn, 1e-10 * fn);
    EXPECT_NEAR(p.fy[0], fs, 1e-10 * fn);
    EXPECT_NEAR(p.torque[0], -kR * fs, 1e-10 * fn * kR);
    EXPECT_EQ(p.vx[1], 0.0);
}

}  // namespace
}  // namespace granpipe::test
