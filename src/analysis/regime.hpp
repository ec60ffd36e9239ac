// The flow regime of one run, from numbers its analysis measured (docs/regimes.md):
// jammed, free fall, density waves or uniform flow, decided in that order by one
// threshold test each, with a margin: how far the run is from the nearest threshold
// whose crossing would change the verdict, relative to that threshold (0: on it; capped
// at 1), so that borderline members of a sweep show.
#pragma once

#include <cstdint>
#include <string>

namespace granpipe::analysis {

enum class FlowRegime { FreeFall, DensityWaves, UniformFlow, Jammed };

/// "free_fall", "density_waves", "uniform_flow", "jammed".
const char* regime_name(FlowRegime regime);

/// The thresholds of the criteria (docs/regimes.md gives the reasons for each).
struct RegimeThresholds {
    /// Jammed: at least this fraction of the grains at rest in the last state (the jam
    /// detection's own threshold, analysis/jam.hpp) ...
    double jammed_resting_fraction = 0.5;
    /// ... for at least this fraction of the run's steps (the sustained window).
    double jammed_window_fraction = 0.1;
    /// Free fall: at the end of the run the kinetic energy falls short of the free-fall
    /// energy 1/2 M (g t)^2 by less than this fraction (the transition's tolerance,
    /// analysis/transition.hpp).
    double free_fall_shortfall = 0.05;
    /// Density waves: at least this many plugs per density sample on average ...
    double wave_plugs_per_sample = 0.5;
    /// ... and at least this many plug births and deaths (nucleations + dissolutions of
    /// the tracked plugs): plugs that form and dissolve, not one frozen clump.
    double wave_turnover = 2.0;
};

/// What the classifier reads, all from a run's outputs and analysis.
struct RegimeInputs {
    std::int64_t run_steps = 0;          ///< the last step of the run (> 0)
    double final_resting_fraction = 0;   ///< grains at rest in the last state
    std::int64_t jammed_from_step = -1;  ///< first state of the final jammed run; -1: none
    double free_fall_shortfall = 0;      ///< 1 - e_kin / E_ff at the last energy sample
    double plugs_per_sample = 0;         ///< mean over the regime's density samples
    double plug_turnover = 0;            ///< nucleations + dissolutions
};

/// One threshold test on the decision path.
struct RegimeTest {
    std::string quantity;  ///< its name, as in docs/regimes.md
    double value = 0;
    double threshold = 0;
    bool passed = false;  ///< value >= threshold (free fall: value < threshold)
    double margin = 0;    ///< min(1, |value - threshold| / threshold)
};

struct RegimeVerdict {
    FlowRegime regime = FlowRegime::UniformFlow;
    /// The distance to the nearest threshold that would change the verdict (see the file
    /// comment): the smallest margin of the decisions taken on the path.
    double margin = 0;
    std::string deciding;  ///< the quantity whose threshold is that nearest one
};

/// Classifies. Throws granpipe::InputError for run_steps <= 0 or a non-finite input.
RegimeVerdict classify_regime(const RegimeInputs& in, const RegimeThresholds& t = {});

/// The sustained jam window as a fraction of the run: (run_steps - jammed_from_step) /
/// run_steps, 0 without a jam.
double jammed_window_fraction(const RegimeInputs& in);

}  // namespace granpipe::analysis
