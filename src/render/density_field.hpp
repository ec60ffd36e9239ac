// Samples of the area fraction along the periodic pipe, one row per sample in time:
// the input of the space-time diagram (the paper's Fig. 4) and of the density profile.
// Also the change to the frame co-moving with the centre of mass.
#pragma once

#include "observe/density_series.hpp"

namespace granpipe::render {

/// The recorded density field (observe/density_series.hpp). The space-time diagrams
/// add a time axis in seconds when time_s is given.
using DensityField = granpipe::DensitySeries;

/// Throws std::invalid_argument unless rows, steps and (if given) x_com agree in
/// number, every row has the same number of bins, and L, w are positive.
void validate(const DensityField& field);

/// The field seen from the centre of mass: row r becomes phi_r(xi + x_com_r) for
/// xi = x - x_com in [-L/2, L/2), wrapped periodically; bin 0 starts at xi = -L/2.
/// Shifts are by whole bins (nearest), so the grey levels stay the measured ones.
/// Requires x_com_m; the result has no x_com_m.
DensityField to_comoving_frame(const DensityField& field);

}  // namespace granpipe::render
