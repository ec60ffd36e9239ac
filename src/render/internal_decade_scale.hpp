// Internal to render/: a power of ten taken out of an axis's numbers and written into its
// label ("energy (10^-3 J)"), so that PLplot never adds its own "(x10^-3)" multiplier,
// which floats beside the axis, away from the label it belongs to.
#pragma once

#include <string>

namespace granpipe::render::internal {

struct DecadeScale {
    int exponent = 0;  ///< numbers are drawn as v / 10^exponent

    double apply(double v) const;
    /// "" for exponent 0, else "10#u-3#d " (PLplot text escapes), to put before a unit.
    std::string factor_text() const;
    /// `label` with the factor written in: "v (m/s)" -> "v (10^-3 m/s)", or with
    /// " (×10^-3)" appended when the label has no "(unit)" at its end.
    std::string label(const std::string& label) const;
};

/// Exponent 0 while the largest magnitude is in [0.1, 1e5), where PLplot writes plain
/// numbers; otherwise a multiple of 3 that brings it into [1, 1000).
DecadeScale decade_scale_for(double max_abs);

}  // namespace granpipe::render::internal
