#include "analysis/regime.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/error.hpp"

namespace granpipe::analysis {

namespace {

RegimeTest at_least(const char* quantity, double value, double threshold) {
    const double margin = std::min(1.0, std::abs(value - threshold) / threshold);
    return {quantity, value, threshold, value >= threshold, margin};
}

/// A decision that holds when every test passes: if it holds, the nearest flip is the
/// smallest margin; if not, every failing test must cross, so the flip is the largest
/// margin among the failing ones.
struct Decision {
    bool holds = true;
    double margin = 0;
    std::string deciding;
};

Decision all_of(const std::vector<RegimeTest>& tests) {
    Decision d;
    d.holds = std::all_of(tests.begin(), tests.end(), [](const RegimeTest& t) { return t.passed; });
    d.margin = d.holds ? 2.0 : -1.0;
    for (const RegimeTest& t : tests) {
        if (d.holds ? t.margin < d.margin : (!t.passed && t.margin > d.margin)) {
            d.margin = t.margin;
            d.deciding = t.quantity;
        }
    }
    return d;
}

void check_finite(double v, const char* name) {
    if (!std::isfinite(v))
        throw InputError(fmt::format("regime classification: {} is not finite", name));
}

}  // namespace

const char* regime_name(FlowRegime regime) {
    switch (regime) {
        case FlowRegime::FreeFall:
            return "free_fall";
        case FlowRegime::DensityWaves:
            return "density_waves";
        case FlowRegime::UniformFlow:
            return "uniform_flow";
        case FlowRegime::Jammed:
            return "jammed";
    }
    return "unknown";
}

double jammed_window_fraction(const RegimeInputs& in) {
    if (in.jammed_from_step < 0) return 0.0;
    return static_cast<double>(in.run_steps - in.jammed_from_step) /
           static_cast<double>(in.run_steps);
}

RegimeVerdict classify_regime(const RegimeInputs& in, const RegimeThresholds& t) {
    if (in.run_steps <= 0)
        throw InputError(
            fmt::format("regime classification: the run has {} steps (needs > 0)", in.run_steps));
    check_finite(in.final_resting_fraction, "the final resting fraction");
    check_finite(in.free_fall_shortfall, "the free-fall shortfall");
    check_finite(in.plugs_per_sample, "the plugs per sample");
    check_finite(in.plug_turnover, "the plug turnover");

    // The decisions in order; the verdict's margin is the smallest over the path taken.
    RegimeVerdict v;
    v.margin = 2.0;
    auto take = [&](const Decision& d) {
        if (d.margin < v.margin) {
            v.margin = d.margin;
            v.deciding = d.deciding;
        }
        return d.holds;
    };
    if (take(all_of({at_least("final_resting_fraction", in.final_resting_fraction,
                              t.jammed_resting_fraction),
                     at_least("jammed_window_fraction", jammed_window_fraction(in),
                              t.jammed_window_fraction)}))) {
        v.regime = FlowRegime::Jammed;
        return v;
    }
    // Free fall is a shortfall below its threshold: the test is passed the other way.
    RegimeTest fall =
        at_least("free_fall_shortfall", in.free_fall_shortfall, t.free_fall_shortfall);
    fall.passed = !fall.passed;
    if (take(all_of({fall}))) {
        v.regime = FlowRegime::FreeFall;
        return v;
    }
    if (take(all_of({at_least("plugs_per_sample", in.plugs_per_sample, t.wave_plugs_per_sample),
                     at_least("plug_turnover", in.plug_turnover, t.wave_turnover)}))) {
        v.regime = FlowRegime::DensityWaves;
        return v;
    }
    v.regime = FlowRegime::UniformFlow;
    return v;
}

}  // namespace granpipe::analysis
