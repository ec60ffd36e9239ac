// Area fraction of grains along the pipe axis (issue "See the flow", item 1): the pipe
// is cut into bins of equal length along x; a grain's area is shared exactly between
// the bins its disc overlaps (circular-segment areas), periodic across x = L. The area
// fraction divides by bin length times the free width of the pipe (between the wall
// grains' inner surfaces for a rough wall, between the lines for a flat wall).
#pragma once

#include <vector>

#include "state/particles.hpp"

namespace granpipe {

struct DensityBins {
    double length_m;      ///< periodic length L
    int bins;             ///< number of bins; bin width = L / bins
    double free_width_m;  ///< the cross-section the grains can fill
    double bin_width() const { return length_m / bins; }
};

/// Bins of width as close to bin_m as divides L evenly.
DensityBins make_density_bins(double length_m, double bin_m, double free_width_m);

/// Area of the part of a disc of radius r left of a vertical line at offset u from its
/// centre (u in [-r, r]; clamped outside): r^2 acos(-u/r) + u sqrt(r^2 - u^2).
double disc_area_left_of(double u, double r);

/// Area fraction per bin of the owned grains into `phi` (resized to bins.bins; reused
/// between calls, no allocation once sized).
void area_fraction(const Particles& p, const DensityBins& bins, std::vector<double>& phi);

/// Mean axial position of the grains (m), unwrapped (image counts included): its
/// differences give the centre-of-mass velocity.
double centre_of_mass_x(const Particles& p, double length_m);

}  // namespace granpipe
