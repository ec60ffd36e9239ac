// Twin-run divergence rate and field correlation.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "analysis/divergence.hpp"
#include "core/random.hpp"

namespace ga = granpipe::analysis;

TEST(Divergence, KnownExponentialRateRecovered) {
    // d = floor + growth saturating at 1: d0 = 1e-8, lambda = 3 /s.
    const double lambda = 3.0, d0 = 1e-8, floor = 1e-8;
    granpipe::Random rng(41);
    std::vector<double> t, d;
    for (int i = 0; i < 1000; ++i) {
        const double ti = 0.01 * i;
        const double g = d0 * std::exp(lambda * ti);
        t.push_back(ti);
        d.push_back((floor + g / (1.0 + g)) * std::exp(0.05 * rng.normal()));
    }
    const auto r = ga::fit_divergence(t, d);
    EXPECT_EQ(r.range_method, "automatic");
    EXPECT_TRUE(r.range_ok);
    EXPECT_NEAR(r.rate_per_s, lambda, 0.03 * lambda);
    EXPECT_LT(r.rate_error_per_s, 0.03 * lambda);
    EXPECT_GT(r.e_folds, 5.0);
    // A given range is honoured.
    ga::DivergenceParams p;
    p.t_lo_s = 2.0;
    p.t_hi_s = 4.0;
    const auto g = ga::fit_divergence(t, d, p);
    EXPECT_NEAR(g.t_lo_s, 2.0, 0.011);
    EXPECT_NEAR(g.rate_per_s, lambda, 0.05 * lambda);
}

TEST(Divergence, FieldCorrelationAndDistance) {
    granpipe::DensitySeries a, b;
    a.bin_width_m = b.bin_width_m = 0.01;
    granpipe::Random rng(42);
    for (int k = 0; k < 3; ++k) {
        std::vector<double> pa(64), pb(64);
        for (std::size_t i = 0; i < 64; ++i) {
            pa[i] = rng.uniform();
            pb[i] = k == 0 ? pa[i] : (k == 1 ? 1.0 - pa[i] : rng.uniform());
        }
        a.phi.push_back(pa);
        b.phi.push_back(pb);
    }
    const auto r = ga::field_correlation(a, b);
    EXPECT_NEAR(r[0], 1.0, 1e-12);
    EXPECT_NEAR(r[1], -1.0, 1e-12);
    EXPECT_LT(std::fabs(r[2]), 0.4);
    EXPECT_DOUBLE_EQ(ga::field_distance(a, b)[0], 0.0);
}
