// The laws with history against LAMMPS itself (Debian's `lmp`, pair_style granular): the
// same two-grain and ten-grain states run by both, velocity Verlet in both, and the final
// positions, velocities and spins compared grain by grain (docs/verification.md,
// "Contact laws").
//
// The translation (LAMMPS 2021, src/GRANULAR/pair_granular.cpp):
//   linear (N2) + spring_coulomb:  hooke k gamma_N, damping mass_velocity,
//     tangential linear_history kappa k (gamma_S/gamma_N) mu
//   hertz (N1) + spring_coulomb:   hertz k_N/sqrt(R_eff) gamma_N (LAMMPS: F = k a xi with
//     a = sqrt(R_eff xi)), tangential mindlin (3/2) kappa k_N/sqrt(R_eff) (LAMMPS: k_t a)
//   rolling spring_coulomb (R1):   rolling sds k_r gamma_r m_eff mu_r (LAMMPS' rolling
//     damping is not scaled by m_eff: the states are monodisperse, one m_eff)
// Both truncate the spring at the Coulomb limit with the dashpot (H3), skip the history
// update in the initial force evaluation (H1) and take the slip speed with the radii.
// One known difference remains: LAMMPS turns the tangential force with the arm r - xi/2,
// granpipe (by default, as the paper) with r; the spins differ at O(xi/R) = 3e-3 of what
// the contacts change. A law other than LAMMPS' (the paper's, without history) is shown to
// differ by far more, so the comparison can tell.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli/cli_test_util.hpp"
#include "core/random.hpp"
#include "support/particle_factory.hpp"

namespace granpipe::test {
namespace {

namespace fs = std::filesystem;

constexpr double kR = 0.01;          // m, every grain
constexpr double kDensity = 1000.0;  // kg/m^3
constexpr double kDt = 1e-6;         // s
constexpr double kBox = 1.0;         // m, periodic along x; y in [0, kBox]
constexpr double kGamma = 500.0;     // 1/s: gamma_N = gamma_S
constexpr double kMu = 0.4, kKappa = 0.8;

struct Grain {
    double x, y, vx, vy, omega, mass;
};

/// The contact law of a case, in granpipe's terms.
struct Case {
    const char* name;
    NormalModel normal;
    double stiffness;  // k_N (N/m^1.5) for Hertz, k (N/m) for linear
    bool rolling;
};

ContactLaw granpipe_law(const Case& c) {
    ContactLaw law;
    law.normal_model = c.normal;
    law.k_n = c.stiffness;
    law.k_n_linear = c.stiffness;
    law.gamma_n = law.gamma_s = kGamma;
    law.mu = kMu;
    law.tangential_model = TangentialModel::SpringCoulomb;
    law.k_t_ratio = kKappa;
    if (c.rolling) {
        law.rolling_model = RollingModel::SpringCoulomb;
        law.k_roll = 2e5;  // N/m: a rolling oscillation of about 300 steps
        law.gamma_roll = kGamma;
        law.mu_roll = 0.05;
    }
    return law;
}

/// The same law as a LAMMPS pair_coeff (see the file comment).
std::string lammps_coeff(const Case& c, const ContactLaw& law, double m_eff) {
    const double r_eff = kR / 2.0;
    std::string s;
    if (c.normal == NormalModel::Hertz) {
        const double k = law.k_n / std::sqrt(r_eff);
        s = fmt::format(
            "hertz {:.17g} {:.17g} damping mass_velocity tangential mindlin {:.17g} "
            "{:.17g} {:.17g}",
            k, law.gamma_n, 1.5 * law.k_t_ratio * k, law.gamma_s / law.gamma_n, law.mu);
    } else {
        s = fmt::format(
            "hooke {:.17g} {:.17g} damping mass_velocity tangential linear_history "
            "{:.17g} {:.17g} {:.17g}",
            law.k_n_linear, law.gamma_n, law.k_t_ratio * law.k_n_linear, law.gamma_s / law.gamma_n,
            law.mu);
    }
    if (c.rolling) {
        s += fmt::format(" rolling sds {:.17g} {:.17g} {:.17g}", law.k_roll, law.gamma_roll * m_eff,
                         law.mu_roll);
    }
    return s;
}

std::vector<GrainSpec> specs(const std::vector<Grain>& grains) {
    std::vector<GrainSpec> out;
    for (const Grain& g : grains) {
        out.push_back({.x = g.x,
                       .y = g.y,
                       .vx = g.vx,
                       .vy = g.vy,
                       .omega = g.omega,
                       .radius = kR,
                       .density = kDensity});
    }
    return out;
}

/// granpipe: `steps` velocity-Verlet steps of `law` from `grains`.
std::vector<Grain> run_granpipe(const std::vector<Grain>& grains, const ContactLaw& law,
                                int steps) {
    SimulationParams params = bare_params(kDt, kBox, 0.2 * kR);
    params.integrator = IntegratorKind::VelocityVerlet;
    params.forces.law = law;
    Simulation sim(make_particles(specs(grains)), params);
    sim.advance(steps);
    const Particles& p = sim.particles();
    std::vector<Grain> out;
    for (std::uint32_t id = 0; id < grains.size(); ++id) {
        const std::size_t i = index_of(p, id);
        out.push_back({unwrapped_x(p, i, kBox), p.y[i], p.vx[i], p.vy[i], p.omega[i], p.mass[i]});
    }
    return out;
}

/// LAMMPS: the same state as a data file, the same steps, the final state by atom id.
std::vector<Grain> run_lmp(const std::vector<Grain>& grains, const std::string& coeff, int steps,
                           const fs::path& dir) {
    std::ostringstream data;
    data << "granpipe state\n\n" << grains.size() << " atoms\n1 atom types\n\n";
    data << fmt::format("0 {0} xlo xhi\n0 {0} ylo yhi\n-0.05 0.05 zlo zhi\n\nAtoms # sphere\n\n",
                        kBox);
    for (std::size_t k = 0; k < grains.size(); ++k) {
        data << fmt::format("{} 1 {:.17g} {:.17g} {:.17g} {:.17g} 0\n", k + 1, 2.0 * kR, kDensity,
                            grains[k].x, grains[k].y);
    }
    data << "\nVelocities\n\n";
    for (std::size_t k = 0; k < grains.size(); ++k) {
        data << fmt::format("{} {:.17g} {:.17g} 0 0 0 {:.17g}\n", k + 1, grains[k].vx, grains[k].vy,
                            grains[k].omega);
    }
    std::ofstream(dir / "state.data") << data.str();
    const std::string input = fmt::format(
        "units si\ndimension 2\nboundary p f p\natom_style sphere\natom_modify map array\n"
        "comm_modify vel yes\nread_data state.data\npair_style granular\npair_coeff * * {}\n"
        "neighbor {} bin\nneigh_modify delay 0 every 1 check yes\nfix move all nve/sphere\n"
        "fix plane all enforce2d\ntimestep {}\nthermo {}\nrun {}\n"
        "write_dump all custom final.dump id mass x y vx vy omegaz modify sort id format float "
        "%.17g\n",
        coeff, 0.2 * kR, kDt, steps, steps);
    const testing::CliResult r = testing::run_lammps(input, dir, "in.laws");
    EXPECT_EQ(r.status, 0) << r.output;
    std::ifstream dump(dir / "final.dump");
    std::string line;
    while (std::getline(dump, line) && line.rfind("ITEM: ATOMS", 0) != 0) {
    }
    std::vector<Grain> out(grains.size());
    long id;
    Grain g;
    while (dump >> id >> g.mass >> g.x >> g.y >> g.vx >> g.vy >> g.omega) {
        out.at(static_cast<std::size_t>(id - 1)) = g;
    }
    return out;
}

/// Largest differences, each over the largest change the contacts made to that quantity
/// in either code (positions: over the largest displacement from the free flight).
struct Agreement {
    double position, velocity, spin;
};

Agreement compare(const std::vector<Grain>& start, const std::vector<Grain>& a,
                  const std::vector<Grain>& b, int steps) {
    double dx = 0, dv = 0, dw = 0, sx = 0, sv = 0, sw = 0;
    const double t = steps * kDt;
    for (std::size_t k = 0; k < start.size(); ++k) {
        const Grain& s = start[k];
        dx = std::max({dx, std::fabs(a[k].x - b[k].x), std::fabs(a[k].y - b[k].y)});
        dv = std::max({dv, std::fabs(a[k].vx - b[k].vx), std::fabs(a[k].vy - b[k].vy)});
        dw = std::max(dw, std::fabs(a[k].omega - b[k].omega));
        sx = std::max({sx, std::fabs(a[k].x - s.x - s.vx * t), std::fabs(a[k].y - s.y - s.vy * t)});
        sv = std::max({sv, std::fabs(a[k].vx - s.vx), std::fabs(a[k].vy - s.vy)});
        sw = std::max(sw, std::fabs(a[k].omega - s.omega));
    }
    return {dx / sx, dv / sv, dw / sw};
}

/// Two grains meeting obliquely with spin: loading, sliding, sticking, unloading.
std::vector<Grain> two_grains() {
    return {{0.45, 0.5, 0.4, 0.05, 20.0, 0.0}, {0.4695, 0.506, -0.3, -0.1, -10.0, 0.0}};
}

/// Ten grains in a loose cluster, random velocities and spins: several contacts at once,
/// contacts that close, open and close again.
std::vector<Grain> ten_grains() {
    Random rng(16);
    std::vector<Grain> g;
    for (int k = 0; k < 10; ++k) {
        const double x = 0.45 + 0.0206 * (k % 4) + (k / 4 % 2) * 0.0103;
        const double y = 0.5 + 0.0182 * (k / 4);
        g.push_back(
            {x, y, rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(-30.0, 30.0), 0.0});
    }
    return g;
}

void compare_with_lammps(const Case& c, const std::vector<Grain>& grains, int steps,
                         double tolerance) {
    if (!testing::lammps_installed()) GTEST_SKIP() << "LAMMPS (lmp) is not installed";
    testing::ScratchDir dir("lammps_laws");
    const ContactLaw law = granpipe_law(c);
    const double m = sphere_mass(kR, kDensity);
    const std::vector<Grain> ours = run_granpipe(grains, law, steps);
    const std::vector<Grain> theirs =
        run_lmp(grains, lammps_coeff(c, law, m / 2.0), steps, dir.path());
    ASSERT_EQ(theirs.size(), ours.size());
    for (std::size_t k = 0; k < ours.size(); ++k) {
        ASSERT_NEAR(theirs[k].mass / ours[k].mass, 1.0, 1e-14) << "LAMMPS' mass of atom " << k;
    }
    const Agreement got = compare(grains, ours, theirs, steps);
    // The contrast: the paper's law (no history) against LAMMPS' law with history.
    ContactLaw paper = law;
    paper.tangential_model = TangentialModel::ViscousCoulomb;
    paper.rolling_model = RollingModel::None;
    const Agreement other = compare(grains, run_granpipe(grains, paper, steps), theirs, steps);
    std::printf(
        "[lammps %s, %zu grains, %d steps] granpipe vs LAMMPS: position %.2e, velocity %.2e, "
        "spin %.2e of the contacts' change; the paper's law vs LAMMPS: %.2e, %.2e, %.2e\n",
        c.name, grains.size(), steps, got.position, got.velocity, got.spin, other.position,
        other.velocity, other.spin);
    EXPECT_LT(got.position, tolerance);
    EXPECT_LT(got.velocity, tolerance);
    EXPECT_LT(got.spin, tolerance);
    EXPECT_GT(std::max({other.position, other.velocity, other.spin}), 10.0 * tolerance);
}

const Case kLinear{"linear + linear_history", NormalModel::Linear, 1e6, false};
const Case kHertz{"hertz + mindlin", NormalModel::Hertz, 1e8, false};
const Case kHertzRolling{"hertz + mindlin + rolling sds", NormalModel::Hertz, 1e8, true};

TEST(LammpsLaws, TwoGrainsLinearHistory) {
    compare_with_lammps(kLinear, two_grains(), 3000, 1e-2);
}

TEST(LammpsLaws, TwoGrainsMindlin) {
    compare_with_lammps(kHertz, two_grains(), 3000, 1e-2);
}

TEST(LammpsLaws, TenGrainsLinearHistory) {
    compare_with_lammps(kLinear, ten_grains(), 4000, 1e-2);
}

TEST(LammpsLaws, TenGrainsMindlinWithRollingResistance) {
    compare_with_lammps(kHertzRolling, ten_grains(), 4000, 1e-2);
}

}  // namespace
}  // namespace granpipe::test
