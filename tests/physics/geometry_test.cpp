// Initial geometry: the rough wall's spacings (wrap gap included), non-overlapping
// placement of grains (brute force, periodic, against grains and wall grains), the
// truncated Gaussian radii, and the error for too many grains.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "core/error.hpp"
#include "core/random.hpp"
#include "geometry/rough_wall.hpp"
#include "setup/system_builder.hpp"
#include "support/brute_force_contacts.hpp"

namespace granpipe::test {
namespace {

TEST(RoughWall, EveryGapInBoundsIncludingTheWrapGap) {
    struct Case {
        double length, s_min, s_max;
    };
    for (const Case c : {Case{6.66, 0.0075, 0.013}, Case{0.1, 0.0075, 0.013},
                         Case{1.0, 0.01, 0.012}, Case{0.5, 0.0075, 0.03}}) {
        for (std::uint64_t seed = 1; seed <= 200; ++seed) {
            Random rng(seed);
            const std::vector<double> xs = rough_wall_positions(c.length, c.s_min, c.s_max, rng);
            ASSERT_GE(xs.size(), 1u);
            EXPECT_EQ(xs.front(), 0.0);
            for (std::size_t k = 0; k < xs.size(); ++k) {
                const double next = k + 1 < xs.size() ? xs[k + 1] : c.length;  // wrap gap last
                const double gap = next - xs[k];
                ASSERT_GE(gap, c.s_min * (1 - 1e-12)) << "seed " << seed << " gap " << k;
                ASSERT_LE(gap, c.s_max * (1 + 1e-12)) << "seed " << seed << " gap " << k;
                ASSERT_LT(xs[k], c.length);
            }
        }
    }
}

TEST(RoughWall, TooShortPipeIsAnInputError) {
    Random rng(1);
    EXPECT_THROW(rough_wall_positions(0.005, 0.0075, 0.013, rng), InputError);
}

/// Checks a generated state: no grain overlaps a grain or a wall grain (minimum image),
/// every grain inside the pipe, walls at y = 0 and y = D.
void expect_no_overlap(const Config& c) {
    const Particles p = generate_particles(c);
    ASSERT_EQ(p.n_grains, static_cast<std::size_t>(c.grains.count));
    const std::vector<ContactKey> touching = brute_force_contacts(p, c.pipe.length_m);
    EXPECT_TRUE(touching.empty()) << touching.size() << " touching pairs at the start";
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        EXPECT_GE(p.x[i], 0.0);
        EXPECT_LT(p.x[i], c.pipe.length_m);
        EXPECT_GT(p.y[i] - p.radius[i], 0.0);
        EXPECT_LT(p.y[i] + p.radius[i], c.pipe.width_m);
    }
    for (std::size_t w = p.n_grains; w < p.n_local(); ++w) {
        EXPECT_TRUE(p.y[w] == 0.0 || p.y[w] == c.pipe.width_m);
    }
}

TEST(GrainPlacement, NoOverlapMonodisperse) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        Config c;
        c.scenario.seed = seed;
        expect_no_overlap(c);
    }
}

TEST(GrainPlacement, NoOverlapGaussian) {
    for (std::uint64_t seed : {1u, 2u, 3u}) {
        Config c;
        c.scenario.seed = seed;
        c.grains.distribution = RadiusDistribution::Gaussian;
        expect_no_overlap(c);
        // sigma = 0.2 R: the lane packer needs more room (600 grains need ~6.9 m > L),
        // so fewer grains.
        c.grains.count = 500;
        c.grains.radius_sigma_rel = 0.2;
        c.pipe.wall_rows_aligned = false;
        expect_no_overlap(c);
    }
}

TEST(GrainPlacement, NoOverlapDensePipe) {
    // 630 grains, close to the most that fit in the paper's pipe: still no overlap,
    // across the seam too.
    Config c;
    c.grains.count = 630;
    expect_no_overlap(c);
}

TEST(GrainPlacement, BuiltinGaussianScenarioFits) {
    // The built-in scenario poschel1992-gauss (600 grains, sigma = 0.1 R, L = 666 R,
    // D = 5 R) must be constructible for any seed.
    for (std::uint64_t seed = 1; seed <= 20; ++seed) {
        Config c;
        c.scenario.seed = seed;
        c.grains.distribution = RadiusDistribution::Gaussian;
        c.grains.radius_sigma_rel = 0.1;
        EXPECT_NO_THROW(expect_no_overlap(c)) << "seed " << seed;
    }
}

TEST(GrainPlacement, EveryGrainStartsClearOfTheWallsWhateverItsRadius) {
    // Lanes keep the same clearance from the wall grains' inner surfaces (about R/9 for
    // D = 5 R) for small and large grains alike: no polydisperse grain starts touching a
    // wall, so equal and Gaussian radii start their free fall alike.
    for (double sigma : {0.0, 0.1}) {
        Config c;
        c.grains.distribution =
            sigma > 0 ? RadiusDistribution::Gaussian : RadiusDistribution::Monodisperse;
        c.grains.radius_sigma_rel = sigma;
        const Particles p = generate_particles(c);
        const double lo = c.pipe.wall_radius_m, hi = c.pipe.width_m - c.pipe.wall_radius_m;
        double closest = 1.0;
        for (std::size_t i = 0; i < p.n_grains; ++i) {
            closest = std::min({closest, p.y[i] - p.radius[i] - lo, hi - p.y[i] - p.radius[i]});
        }
        EXPECT_GT(closest, 0.1 * c.grains.radius_m) << "sigma " << sigma;
    }
}

TEST(GrainPlacement, GaussianRadiiTruncatedAtThreeSigma) {
    Config c;
    c.grains.count = 10000;
    c.pipe.length_m = 130.0;
    c.grains.distribution = RadiusDistribution::Gaussian;
    const double R = c.grains.radius_m, sigma = c.grains.radius_sigma_rel * R;
    const Particles p = generate_particles(c);
    std::vector<double> r(p.radius.begin(),
                          p.radius.begin() + static_cast<std::ptrdiff_t>(p.n_grains));
    const double n = static_cast<double>(r.size());
    const double mean = std::accumulate(r.begin(), r.end(), 0.0) / n;
    double var = 0.0;
    for (double x : r) var += (x - mean) * (x - mean);
    const double sd = std::sqrt(var / (n - 1));
    // Normal truncated at +-3 sigma: sd = sigma sqrt(1 - 6 phi(3) / (2 Phi(3) - 1)).
    const double phi3 = std::exp(-4.5) / std::sqrt(2.0 * M_PI);
    const double sd_expected = sigma * std::sqrt(1.0 - 6.0 * phi3 / std::erf(3.0 / std::sqrt(2.0)));
    EXPECT_NEAR(mean, R, 4.0 * sd_expected / std::sqrt(n));
    EXPECT_NEAR(sd / sd_expected, 1.0, 0.03);
    const auto [lo, hi] = std::minmax_element(r.begin(), r.end());
    EXPECT_GE(*lo, R - 3.0 * sigma);
    EXPECT_LE(*hi, R + 3.0 * sigma);
    EXPECT_LT(*lo, R - 2.5 * sigma);  // the tails are populated up to the cut
    EXPECT_GT(*hi, R + 2.5 * sigma);
    // Masses and inertia follow the radii (sphere, rho = 1).
    for (std::size_t i = 0; i < 100; ++i) {
        EXPECT_NEAR(p.mass[i], sphere_mass(p.radius[i]), 1e-15 * p.mass[i]);
        EXPECT_NEAR(1.0 / p.inv_inertia[i], 0.4 * p.mass[i] * p.radius[i] * p.radius[i],
                    1e-12 / p.inv_inertia[i]);
    }
}

TEST(GrainPlacement, TooManyGrainsIsAnInputError) {
    Config c;
    c.grains.count = 2000;
    EXPECT_THROW(generate_particles(c), InputError);
    try {
        generate_particles(c);
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("fit"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace granpipe::test
