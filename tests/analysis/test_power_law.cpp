// CSN power-law machinery on synthetic Pareto, exponential, log-normal and truncated
// power-law samples.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "analysis/log_histogram.hpp"
#include "analysis/power_law.hpp"
#include "analysis/power_law_analysis.hpp"
#include "analysis/truncation_test.hpp"
#include "core/error.hpp"
#include "core/random.hpp"

namespace ga = granpipe::analysis;

namespace {

std::vector<double> pareto(std::size_t n, double alpha, double xmin, std::uint64_t seed) {
    granpipe::Random rng(seed);
    std::vector<double> x(n);
    for (double& v : x) v = xmin * std::pow(1.0 - rng.uniform(), -1.0 / (alpha - 1.0));
    return x;
}

std::vector<double> exponential(std::size_t n, double rate, std::uint64_t seed) {
    granpipe::Random rng(seed);
    std::vector<double> x(n);
    for (double& v : x) v = 1.0 - std::log(1.0 - rng.uniform()) / rate;
    return x;
}

}  // namespace

TEST(PowerLaw, ParetoExponentRecoveredAndNotRejected) {
    const auto x = pareto(5000, 2.5, 1.0, 11);
    ga::PowerLawAnalysisParams p;
    p.gof.n_bootstrap = 100;
    const auto a = ga::analyze_power_law(x, p);
    EXPECT_NEAR(a.power_law.alpha, 2.5, 0.1);
    EXPECT_LT(a.power_law.alpha_error, 0.05);
    EXPECT_GT(a.goodness_of_fit.p_value, 0.1);
    EXPECT_FALSE(a.goodness_of_fit.rejected);
    EXPECT_NE(a.vs_exponential.favoured, "exponential");
    const nlohmann::json j = a;
    EXPECT_TRUE(j.contains("goodness_of_fit"));
}

TEST(PowerLaw, CappedXminScanIsExactForSmallSamplesAndCloseForLargeOnes) {
    // Below the cap the scan is the full one, bit for bit.
    const auto small = pareto(800, 2.5, 1.0, 5);
    ga::PowerLawFitParams all, capped;
    all.max_xmin_candidates = 0;
    capped.max_xmin_candidates = 1000;
    const ga::PowerLawFit fs_all = ga::fit_power_law(small, all);
    const ga::PowerLawFit fs_cap = ga::fit_power_law(small, capped);
    EXPECT_EQ(fs_all.xmin, fs_cap.xmin);
    EXPECT_EQ(fs_all.alpha, fs_cap.alpha);
    // Above it: a power law above x_min = 2 on top of uniform values below. The thinned
    // scan finds x_min and alpha as well as the full one, within their errors.
    granpipe::Random rng(9);
    std::vector<double> big = pareto(12000, 2.5, 2.0, 7);
    for (int i = 0; i < 8000; ++i) big.push_back(rng.uniform(0.5, 2.0));
    capped.max_xmin_candidates = 200;
    const ga::PowerLawFit fb_all = ga::fit_power_law(big, all);
    const ga::PowerLawFit fb_cap = ga::fit_power_law(big, capped);
    std::printf(
        "full scan: x_min %.4g alpha %.4g +- %.2g KS %.4g; 200 candidates: x_min %.4g "
        "alpha %.4g KS %.4g\n",
        fb_all.xmin, fb_all.alpha, fb_all.alpha_error, fb_all.ks_distance, fb_cap.xmin,
        fb_cap.alpha, fb_cap.ks_distance);
    EXPECT_GE(fb_all.xmin, 1.9);  // near the true x_min = 2 (the KS scan picks a little above)
    EXPECT_LT(fb_all.xmin, 3.0);
    EXPECT_NEAR(fb_cap.xmin, fb_all.xmin, 0.25 * fb_all.xmin);
    EXPECT_NEAR(fb_cap.alpha, fb_all.alpha, 3.0 * fb_all.alpha_error);
    EXPECT_NEAR(fb_cap.alpha, 2.5, 0.15);
    EXPECT_LE(fb_all.ks_distance, fb_cap.ks_distance);  // the full scan is the optimum
}

TEST(PowerLaw, FixedXminMleMatchesClosedForm) {
    const std::vector<double> x{1.0, 2.0, 4.0, 8.0};
    ga::PowerLawFitParams p;
    p.min_tail = 2;
    p.fixed_xmin = 1.0;
    const auto f = ga::fit_power_law(x, p);
    const double s = std::log(2.0) + std::log(4.0) + std::log(8.0);
    EXPECT_DOUBLE_EQ(f.alpha, 1.0 + 4.0 / s);
    EXPECT_DOUBLE_EQ(f.alpha_error, (f.alpha - 1.0) / 2.0);
}

TEST(PowerLaw, ExponentialRejectedAndFavouredByLikelihoodRatio) {
    const auto x = exponential(5000, 1.0, 12);  // support x >= 1
    ga::PowerLawAnalysisParams p;
    p.gof.n_bootstrap = 50;
    const auto a = ga::analyze_power_law(x, p);
    EXPECT_LE(a.goodness_of_fit.p_value, 0.1);
    EXPECT_TRUE(a.goodness_of_fit.rejected);
    EXPECT_EQ(a.verdict, "rejected");
    // The KS scan pushes x_min into the far tail (a few hundred points), where the LR test
    // has little power (CSN sec. 5); on the whole support it decisively favours the
    // exponential.
    EXPECT_LE(a.vs_exponential.log_likelihood_ratio, 0.0);
    p.fit.fixed_xmin = 1.0;
    p.gof.n_bootstrap = 20;
    const auto w = ga::analyze_power_law(x, p);
    EXPECT_LT(w.vs_exponential.log_likelihood_ratio, 0.0);
    EXPECT_EQ(w.vs_exponential.favoured, "exponential");
    EXPECT_LT(w.vs_exponential.p_value, 1e-6);
    EXPECT_TRUE(w.goodness_of_fit.rejected);
    EXPECT_EQ(w.verdict, "rejected");
}

TEST(PowerLaw, LogNormalTailFitRecoversParametersAndBeatsPowerLaw) {
    granpipe::Random rng(13);
    std::vector<double> x(5000);
    for (double& v : x) v = std::exp(0.5 + 1.0 * rng.normal());
    // Untruncated tail (x_min below all data): the MLE is the sample mean/std of ln x.
    const auto ln = ga::fit_lognormal_tail(x, 1e-6);
    EXPECT_NEAR(ln.mu, 0.5, 0.05);
    EXPECT_NEAR(ln.sigma, 1.0, 0.05);
    // Truncated at x_min = e (ln x >= 1): the truncated MLE still recovers mu, sigma.
    std::vector<double> tail;
    for (double v : x)
        if (v >= std::exp(1.0)) tail.push_back(v);
    const auto lt = ga::fit_lognormal_tail(tail, std::exp(1.0));
    EXPECT_TRUE(lt.converged);
    EXPECT_NEAR(lt.mu, 0.5, 0.3);
    EXPECT_NEAR(lt.sigma, 1.0, 0.2);
    // On that tail the log-normal is at least as likely as a power law.
    ga::PowerLawFitParams fp;
    fp.fixed_xmin = std::exp(1.0);
    const auto pl = ga::fit_power_law(x, fp);
    EXPECT_GE(lt.log_likelihood, pl.log_likelihood);
}

TEST(PowerLaw, TruncatedPowerLawRecoversExponentAndBeatsPlainOne) {
    // Truncated power law alpha = 1.5 on [1, 100] by inverse CDF.
    granpipe::Random rng(14);
    const double a = 1.5, lo = 1.0, hi = 100.0, s = 1.0 - a;
    std::vector<double> x(4000);
    for (double& v : x) {
        const double u = rng.uniform();
        v = std::pow(std::pow(lo, s) + u * (std::pow(hi, s) - std::pow(lo, s)), 1.0 / s);
    }
    const auto f = ga::fit_truncated_power_law(x, lo, hi);
    EXPECT_TRUE(f.converged);
    EXPECT_NEAR(f.alpha, a, 4.0 * f.alpha_error + 0.02);
    EXPECT_LT(f.ks_distance, 0.03);
    // alpha < 1 is admissible on a bounded support (uniform data: alpha = 0).
    std::vector<double> u(4000);
    for (double& v : u) v = rng.uniform(1.0, 100.0);
    EXPECT_NEAR(ga::fit_truncated_power_law(u, 1.0, 100.0).alpha, 0.0, 0.1);

    ga::PowerLawAnalysisParams p;
    p.gof.n_bootstrap = 20;
    p.fit.fixed_xmin = lo;
    p.xmax = hi;
    const auto r = ga::analyze_power_law(x, p);
    EXPECT_GT(r.truncated_power_law.log_likelihood, r.power_law.log_likelihood);
    EXPECT_EQ(r.truncated_vs_plain.favoured, "truncated_power_law");
}

/// Power law alpha on [lo, hi] by inverse CDF.
std::vector<double> truncated_pareto(std::size_t n, double alpha, double lo, double hi,
                                     granpipe::Random& rng) {
    const double s = 1.0 - alpha;
    std::vector<double> x(n);
    for (double& v : x)
        v = std::pow(std::pow(lo, s) + rng.uniform() * (std::pow(hi, s) - std::pow(lo, s)),
                     1.0 / s);
    return x;
}

TEST(TruncationTest, FalseAlarmRateOnParetoSamplesIsNominal) {
    // 1,000 pure Pareto samples of 300 values: under the plain power law, p < 0.05 should
    // come out for 5 % of them (binomial sd 0.7 %), p < 0.1 for 10 %.
    int below_5 = 0, below_10 = 0;
    constexpr int kSamples = 1000;
    for (int k = 0; k < kSamples; ++k) {
        const auto x = pareto(300, k % 2 ? 2.5 : 1.7, 1.0, 1000 + k);
        const ga::TruncationTest t = ga::truncation_test(x, 1.0);
        EXPECT_GE(t.log_likelihood_ratio, 0.0);
        below_5 += t.p_value < 0.05;
        below_10 += t.p_value < 0.1;
    }
    std::printf("Pareto samples with p < 0.05: %d of %d; p < 0.1: %d\n", below_5, kSamples,
                below_10);
    EXPECT_GE(below_5, 30);  // 3.0 % to 7.5 %: about 3 standard deviations around 5 %
    EXPECT_LE(below_5, 75);
    EXPECT_GE(below_10, 70);
    EXPECT_LE(below_10, 135);
}

TEST(TruncationTest, NestedLikelihoodRatioInTheFullAssessment) {
    // Through analyze_power_law, with x_min scanned by KS as in a run's analysis. Vuong's
    // test on these nested models favoured the truncated law for every sample (p ~ 1e-6).
    int below_5 = 0;
    ga::PowerLawAnalysisParams p;
    p.gof.n_bootstrap = 1;
    for (int k = 0; k < 40; ++k) {
        const nlohmann::json j = ga::analyze_power_law(pareto(600, 2.5, 1.0, 500 + k), p);
        below_5 += j["truncated_vs_plain"]["p_value"].get<double>() < 0.05;
    }
    std::printf("Pareto samples (x_min scanned) with truncation p < 0.05: %d of 40\n", below_5);
    EXPECT_LE(below_5, 6);  // 5 % of 40 is 2; 6 has a chance below 1 % under the nominal rate
}

TEST(TruncationTest, DetectsTruncation) {
    granpipe::Random rng(21);
    // Strong: alpha 1.5 on [1, 100], 4,000 values (F(100) = 0.9 for the plain law).
    const ga::TruncationTest strong =
        ga::truncation_test(truncated_pareto(4000, 1.5, 1, 100, rng), 1);
    EXPECT_LT(strong.p_value, 1e-50);
    EXPECT_EQ(strong.favoured, "truncated_power_law");
    EXPECT_NEAR(strong.alpha_truncated, 1.5, 0.05);
    // Mild: alpha 2.5 on [1, 10], 300 values: the plain law puts 3 % of its mass above 10,
    // so about 10 values are missing. Detected in most samples at p < 0.05.
    int detected = 0;
    for (int k = 0; k < 50; ++k)
        detected += ga::truncation_test(truncated_pareto(300, 2.5, 1, 10, rng), 1).p_value < 0.05;
    std::printf("mild truncation detected in %d of 50 samples\n", detected);
    EXPECT_GE(detected, 40);
}

TEST(PowerLaw, TailOverLessThanADecadeIsInsufficientRange) {
    // 1 + Exp(1): the KS scan finds a "tail" from about 3 to about 10, half a decade, over
    // which a bend cannot be told from a power law: never "plausible"; "rejected" only if
    // the bootstrap rejects.
    int insufficient = 0;
    for (std::uint64_t seed : {31u, 32u, 33u}) {
        const auto x = exponential(1000, 1.0, seed);
        ga::PowerLawAnalysisParams p;
        p.gof.n_bootstrap = 50;
        const nlohmann::json j = ga::analyze_power_law(x, p);
        const double xmin = j["power_law"]["xmin"].get<double>();
        const double top = *std::max_element(x.begin(), x.end());
        std::printf("1 + Exp(1), seed %llu: tail %.3g to %.3g, bootstrap p %.3g: %s\n",
                    static_cast<unsigned long long>(seed), xmin, top,
                    j["goodness_of_fit"]["p_value"].get<double>(),
                    j["verdict"].get<std::string>().c_str());
        EXPECT_NEAR(j["tail_decades"].get<double>(), std::log10(top / xmin), 1e-12);
        EXPECT_LT(j["tail_decades"].get<double>(), 1.0);
        const bool rejected = j["goodness_of_fit"]["rejected"].get<bool>();
        EXPECT_EQ(j["verdict"].get<std::string>(), rejected ? "rejected" : "insufficient_range");
        insufficient += j["verdict"].get<std::string>() == "insufficient_range";
    }
    EXPECT_GE(insufficient, 2);  // seeds 31 and 33 are not rejected
    // Pareto data over several decades keep the ordinary verdicts.
    ga::PowerLawAnalysisParams p;
    p.gof.n_bootstrap = 50;
    const nlohmann::json j = ga::analyze_power_law(pareto(3000, 2.5, 1.0, 34), p);
    EXPECT_GT(j["tail_decades"].get<double>(), 1.0);
    EXPECT_NE(j["verdict"].get<std::string>(), "insufficient_range");
}

TEST(PowerLaw, TooFewPointsThrows) {
    const std::vector<double> x{1.0, 2.0, 3.0};
    EXPECT_THROW(ga::fit_power_law(x), granpipe::InputError);
}

TEST(LogHistogram, DensityIntegratesToOneWithGeometricEdges) {
    const auto x = pareto(2000, 2.5, 1.0, 15);
    const auto h = ga::log_histogram(x, 5.0);
    ASSERT_GE(h.edges.size(), 3u);
    double integral = 0.0;
    std::size_t total = 0;
    for (std::size_t i = 0; i < h.density.size(); ++i) {
        integral += h.density[i] * (h.edges[i + 1] - h.edges[i]);
        total += h.counts[i];
    }
    EXPECT_NEAR(integral, 1.0, 1e-9);
    EXPECT_EQ(total, x.size());
    EXPECT_NEAR(h.edges[2] / h.edges[1], h.edges[1] / h.edges[0], 1e-9);
}
