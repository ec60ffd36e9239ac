// The paper's run in small (docs/model.md, "What the paper reports", 1): the default Config
// (poschel1992) for 60,000 steps. The grains first fall freely, E_k = 1/2 M (g t)^2; the
// flow then brakes, E_k peaks and falls; the rotational energy stays small.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <vector>

#include "observe/energies.hpp"
#include "setup/system_builder.hpp"

namespace granpipe::test {
namespace {

TEST(PaperInSmall, FreeFallThenBraking) {
    const Config c;
    Simulation sim = make_simulation(c);
    const double M = total_grain_mass(sim.particles());
    const double g = c.integration.gravity_m_s2, dt = c.integration.dt_s;
    std::vector<double> kin, rot;
    std::vector<long> step;
    double worst_free_fall = 0.0;
    for (long n = 100; n <= 60000; n += 100) {
        sim.advance(100);
        const Energies e = compute_energies(sim.particles());
        kin.push_back(e.kinetic);
        rot.push_back(e.rotational);
        step.push_back(n);
        const double t = static_cast<double>(n) * dt;
        const double free_fall = 0.5 * M * g * g * t * t;
        if (n >= 500 && n <= 5000) {
            worst_free_fall = std::max(worst_free_fall, std::fabs(e.kinetic / free_fall - 1.0));
        }
        if (n <= 5000) {
            EXPECT_NEAR(e.axial / free_fall, 1.0, 0.02) << "step " << n;
        }
    }
    const auto peak = std::max_element(kin.begin(), kin.end());
    const long peak_step = step[static_cast<std::size_t>(peak - kin.begin())];
    double rot_ratio = 0.0;
    for (std::size_t k = 0; k < kin.size(); ++k) {
        if (step[k] > 10000) rot_ratio = std::max(rot_ratio, rot[k] / kin[k]);
    }
    std::printf(
        "[paper] free-fall max rel deviation (steps 500-5000) %.3e; peak E_k %.4e J at step %ld; "
        "last/peak %.3f; max E_r/E_k after 10000 %.3e\n",
        worst_free_fall, *peak, peak_step, kin.back() / *peak, rot_ratio);
    EXPECT_LT(worst_free_fall, 0.02);
    EXPECT_GE(peak_step, 15000);
    EXPECT_LE(peak_step, 60000);
    EXPECT_LT(kin.back(), 0.7 * *peak);
    EXPECT_LT(rot_ratio, 0.1);
}

}  // namespace
}  // namespace granpipe::test
