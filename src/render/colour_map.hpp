// The colour maps of the figures, defined once so that a Cairo drawing and its
// PLplot colour bar agree: a sequential map (viridis-like, dark = slow) for grain
// speed and a grey ramp (white = empty, black = dense) for area fraction.
#pragma once

#include <span>

namespace granpipe::render {

struct Rgb {
    double r = 0.0;  ///< 0..1
    double g = 0.0;
    double b = 0.0;
};

/// A piecewise-linear colour map through anchors at evenly spaced positions.
struct ColourMap {
    std::span<const Rgb> anchors;
    /// Colour at t in [0, 1] (clamped).
    Rgb at(double t) const;
};

/// Sequential map for speeds (perceptually ordered, prints in grey as dark->light).
ColourMap speed_colour_map();
/// White at 0 -> black at 1: dark = dense, as in the paper's Fig. 5.
ColourMap density_grey_map();

/// Relative luminance of a colour (0 black .. 1 white), to choose a line colour
/// that stays visible on a disc.
double luminance(Rgb c);

}  // namespace granpipe::render
