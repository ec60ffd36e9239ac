// `make validate`: the paper's claims on an ensemble of full-length runs (8 seeds x
// 200,000 steps of poschel1992, under a minute on 2 cores), a twin run and a 30 s run for
// the time spectrum (a few minutes). Each assertion is one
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
    // Dense bands travel faster than the grains (Lee & Leibig 1994).
    EXPECT_GT(mean_of(e, "pattern_velocity_m_s"), 1.3 * mean_of(e, "com_velocity_m_s"));
}

TEST(PaperClaims, TimeSpectrumOfALongRun) {
    // Literature: density fluctuations at a fixed height go as f^(-4/3). A 2 s run cannot
    // resolve the straight part below the grain passage frequency; 30 s can
    // (docs/reproduction.md: 100 s runs give alpha 1.27-1.42 over 0.8-1.2 decades between
    // 1.5 and 23 Hz, 1.33 +- 0.03 across four seeds).
    ScratchDir dir;
    const CliResult r = run_cli(
        "run poschel1992 --steps 3000000 --out long -q --no-figures --set output.snapshot_every=0",
        dir.path());
    ASSERT_EQ(r.status, 0) << r.output;
    const auto a = nlohmann::json::parse(read_text(dir / "long" / "analysis.json"));
    const auto& s = a["time_spectrum"]["slope"];
    ASSERT_TRUE(s.value("available", false)) << s.dump(1);
    EXPECT_GT(s["decades"].get<double>(), 0.7) << s.dump(1);
    EXPECT_LT(s["f_hi_hz"].get<double>(), a["time_spectrum"]["grain_passage_hz"].get<double>());
    EXPECT_NEAR(s["alpha"].get<double>(), 4.0 / 3.0, 0.15) << s.dump(1);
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
