// Ensemble means and two-sample tests.
#include <gtest/gtest.h>

#include <vector>

#include "analysis/ensemble.hpp"
#include "core/random.hpp"

namespace ga = granpipe::analysis;

namespace {
std::vector<double> normals(std::size_t n, double mu, std::uint64_t seed) {
    granpipe::Random rng(seed);
    std::vector<double> x(n);
    for (double& v : x) v = mu + rng.normal();
    return x;
}
}  // namespace

TEST(Ensemble, SummaryMeanAndError) {
    const std::vector<double> x{1.0, 2.0, 3.0, 4.0};
    const auto s = ga::ensemble_summary(x);
    EXPECT_DOUBLE_EQ(s.mean, 2.5);
    EXPECT_NEAR(s.standard_error, std::sqrt(5.0 / 3.0) / 2.0, 1e-12);
}

TEST(Ensemble, SameDistributionNotDifferentShiftedIs) {
    const auto a = normals(200, 0.0, 51), b = normals(200, 0.0, 52), c = normals(200, 0.6, 53);
    EXPECT_FALSE(ga::welch_t_test(a, b).different);
    EXPECT_FALSE(ga::ks_two_sample(a, b).different);
    EXPECT_TRUE(ga::welch_t_test(a, c).different);
    EXPECT_TRUE(ga::ks_two_sample(a, c).different);
    EXPECT_GT(ga::ks_two_sample(a, b).p_value, 0.01);
    EXPECT_LT(ga::welch_t_test(a, c).p_value, 1e-4);
}

TEST(Ensemble, KolmogorovDistributionKnownValues) {
    // Q_KS(1.358) = 0.05 and Q_KS(1.628) = 0.01 (tabulated critical values).
    EXPECT_NEAR(ga::kolmogorov_q(1.358), 0.05, 1e-3);
    EXPECT_NEAR(ga::kolmogorov_q(1.628), 0.01, 3e-4);
    EXPECT_DOUBLE_EQ(ga::kolmogorov_q(0.0), 1.0);
}
