// `make validate`: the paper's claims on an ensemble of full-length runs (8 seeds x
// 200,000 steps of poschel1992, under a minute on 2 cores, plus a twin run). Each assertion is one
// claim of docs/model.md, "What the paper reports", with a margin around what
// docs/reproduction.md measured; a change in the physics that breaks a claim fails here.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_test_util.hpp"

namespace granpipe::testing {
namespace {

double mean_of(const nlohmann::json& ensemble, const char* observable) {
    return ensemble["summary"][observable]["mean"].get<double>();
}

TEST(PaperClaims, EnsembleOfEightFullRuns) {
    ScratchDir dir;
    const CliResult r = run_cli("ensemble poschel1992 --seeds 8 --jobs 2 --out ens", dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    const auto e = nlohmann::json::parse(read_text(dir / "ens" / "ensemble.json"));

    // 1. Free fall, then a transition where grains are braked hard.
    EXPECT_GT(mean_of(e, "departure_step"), 10000);
    EXPECT_LT(mean_of(e, "peak_step"), 40000);
    EXPECT_GT(mean_of(e, "peak_e_kin_J"), 2.0 * mean_of(e, "plateau_e_kin_J"));
    // ... and from then on a nearly constant kinetic energy, a small rotational one.
    EXPECT_LT(mean_of(e, "plateau_e_kin_relative_fluctuation"), 0.1);
    EXPECT_LT(mean_of(e, "plateau_rot_over_kin"), 0.1);
    // 2. Density waves: plugs that converge (merge) and diverge (split).
    EXPECT_GT(mean_of(e, "plugs_per_sample"), 5.0);
    EXPECT_GT(mean_of(e, "merges"), 50.0);
    EXPECT_GT(mean_of(e, "splits"), 50.0);
    // Literature: density fluctuations at a fixed height go as f^(-4/3).
    EXPECT_NEAR(mean_of(e, "time_spectrum_alpha"), 4.0 / 3.0, 0.2);
}

TEST(PaperClaims, TinyPerturbationGrowsExponentially) {
    ScratchDir dir;
    const CliResult r = run_cli(
        "twin poschel1992 --epsilon 1e-9 --steps 100000 --out twin -q "
        "--no-figures --no-analysis",
        dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    const auto t = nlohmann::json::parse(read_text(dir / "twin" / "twin.json"));
    ASSERT_TRUE(t.contains("divergence")) << t.dump(1);
    const auto& d = t["divergence"];
    ASSERT_TRUE(d.value("available", true)) << d.dump(1);
    EXPECT_GT(d["rate_per_s"].get<double>(), 50.0) << d.dump(1);
    EXPECT_GT(t["max_separation"].get<double>(), 1e6 * t["initial_separation"].get<double>());
}

}  // namespace
}  // namespace granpipe::testing
