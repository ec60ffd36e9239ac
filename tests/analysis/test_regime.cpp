// The regime classifier on synthetic inputs whose answer is known: one run of each
// regime, far from every threshold, and borderline runs whose margin is the distance to
// the threshold they sit next to.
#include <gtest/gtest.h>

#include <limits>

#include "analysis/regime.hpp"
#include "core/error.hpp"

namespace ga = granpipe::analysis;

namespace {

/// A run of 100,000 steps that fell, made waves and kept flowing.
ga::RegimeInputs waves() {
    ga::RegimeInputs in;
    in.run_steps = 100000;
    in.final_resting_fraction = 0.02;
    in.jammed_from_step = -1;
    in.free_fall_shortfall = 0.9;
    in.plugs_per_sample = 3.0;
    in.plug_turnover = 40;
    return in;
}

}  // namespace

TEST(Regime, Names) {
    EXPECT_STREQ(ga::regime_name(ga::FlowRegime::FreeFall), "free_fall");
    EXPECT_STREQ(ga::regime_name(ga::FlowRegime::DensityWaves), "density_waves");
    EXPECT_STREQ(ga::regime_name(ga::FlowRegime::UniformFlow), "uniform_flow");
    EXPECT_STREQ(ga::regime_name(ga::FlowRegime::Jammed), "jammed");
}

TEST(Regime, EachRegimeFarFromItsThresholds) {
    const ga::RegimeVerdict w = ga::classify_regime(waves());
    EXPECT_EQ(w.regime, ga::FlowRegime::DensityWaves);
    // Every threshold is far: a jam needs both of its tests to cross, the window's (0
    // against 0.1) the farther, capped at 1; the others are capped too.
    EXPECT_DOUBLE_EQ(w.margin, 1.0);
    EXPECT_EQ(w.deciding, "jammed_window_fraction");

    ga::RegimeInputs fall = waves();
    fall.free_fall_shortfall = 0.001;  // e_kin within 0.1 % of free fall
    fall.plugs_per_sample = 0;
    fall.plug_turnover = 0;
    const ga::RegimeVerdict f = ga::classify_regime(fall);
    EXPECT_EQ(f.regime, ga::FlowRegime::FreeFall);
    EXPECT_NEAR(f.margin, 0.98, 1e-12);  // |0.001 - 0.05| / 0.05
    EXPECT_EQ(f.deciding, "free_fall_shortfall");

    ga::RegimeInputs uniform = waves();
    uniform.final_resting_fraction = 0.0;
    uniform.plugs_per_sample = 0.0;
    uniform.plug_turnover = 0;
    const ga::RegimeVerdict u = ga::classify_regime(uniform);
    EXPECT_EQ(u.regime, ga::FlowRegime::UniformFlow);
    EXPECT_DOUBLE_EQ(u.margin, 1.0);

    ga::RegimeInputs jam = waves();
    jam.final_resting_fraction = 0.9;
    jam.jammed_from_step = 50000;  // the last half of the run
    const ga::RegimeVerdict j = ga::classify_regime(jam);
    EXPECT_EQ(j.regime, ga::FlowRegime::Jammed);
    EXPECT_NEAR(j.margin, 0.8, 1e-12);  // |0.9 - 0.5| / 0.5; the window's is capped at 1
    EXPECT_EQ(j.deciding, "final_resting_fraction");
}

TEST(Regime, ABriefClogAtTheEndIsNotAJam) {
    ga::RegimeInputs in = waves();
    in.final_resting_fraction = 0.8;
    in.jammed_from_step = 99000;  // 1 % of the run: below the 10 % window
    const ga::RegimeVerdict v = ga::classify_regime(in);
    EXPECT_EQ(v.regime, ga::FlowRegime::DensityWaves);
    EXPECT_NEAR(ga::jammed_window_fraction(in), 0.01, 1e-15);
    // The resting fraction passes its test; the window must reach 0.1 to make it a jam:
    // |0.01 - 0.1| / 0.1 = 0.9. The wave tests are farther (capped at 1).
    EXPECT_NEAR(v.margin, 0.9, 1e-12);
    EXPECT_EQ(v.deciding, "jammed_window_fraction");
}

TEST(Regime, BorderlineMembersHaveSmallMargins) {
    // Plugs in just over half the samples: waves, 2 % above the threshold.
    ga::RegimeInputs in = waves();
    in.plugs_per_sample = 0.51;
    ga::RegimeVerdict v = ga::classify_regime(in);
    EXPECT_EQ(v.regime, ga::FlowRegime::DensityWaves);
    EXPECT_NEAR(v.margin, 0.02, 1e-12);
    EXPECT_EQ(v.deciding, "plugs_per_sample");
    // Just under: uniform flow, by the same distance.
    in.plugs_per_sample = 0.49;
    v = ga::classify_regime(in);
    EXPECT_EQ(v.regime, ga::FlowRegime::UniformFlow);
    EXPECT_NEAR(v.margin, 0.02, 1e-12);
    EXPECT_EQ(v.deciding, "plugs_per_sample");
    // Exactly on the threshold counts as reaching it, with margin 0.
    in.plugs_per_sample = 0.5;
    v = ga::classify_regime(in);
    EXPECT_EQ(v.regime, ga::FlowRegime::DensityWaves);
    EXPECT_DOUBLE_EQ(v.margin, 0.0);
    // Free fall about to end: 4.5 % short of the free-fall energy (threshold 5 %).
    ga::RegimeInputs fall = waves();
    fall.free_fall_shortfall = 0.045;
    v = ga::classify_regime(fall);
    EXPECT_EQ(v.regime, ga::FlowRegime::FreeFall);
    EXPECT_NEAR(v.margin, 0.1, 1e-12);
    EXPECT_EQ(v.deciding, "free_fall_shortfall");
}

TEST(Regime, ThresholdsAreParameters) {
    ga::RegimeThresholds t;
    t.wave_turnover = 100;  // the waves' 40 births and deaths no longer suffice
    const ga::RegimeVerdict v = ga::classify_regime(waves(), t);
    EXPECT_EQ(v.regime, ga::FlowRegime::UniformFlow);
    EXPECT_NEAR(v.margin, 0.6, 1e-12);
    EXPECT_EQ(v.deciding, "plug_turnover");
}

TEST(Regime, RefusesBadInputs) {
    ga::RegimeInputs in = waves();
    in.run_steps = 0;
    EXPECT_THROW(ga::classify_regime(in), granpipe::InputError);
    in = waves();
    in.plugs_per_sample = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(ga::classify_regime(in), granpipe::InputError);
}
