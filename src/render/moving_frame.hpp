// The recorded density field (observe/density_series.hpp) as the space-time diagrams
// (the paper's Fig. 5) and the density profile read it: its checks, and the change to a
// moving frame, with the centre of mass or at a constant speed.
#pragma once

#include <span>
#include <vector>

#include "observe/density_series.hpp"

namespace granpipe::render {

/// Throws std::invalid_argument unless rows, steps and (if given) x_com agree in
/// number, every row has the same number of bins, and L, w are positive.
void validate(const DensitySeries& field);

/// The field seen from a moving origin at x_frame_m[r] in row r: row r becomes
/// phi_r(xi + x_frame_r) for xi = x - x_frame in [-L/2, L/2), wrapped periodically; bin 0
/// starts at xi = -L/2. Shifts are by whole bins (nearest), so the grey levels stay the
/// measured ones. x_frame_m has one value per row (unwrapped or not); the result has no
/// x_com_m.
DensitySeries to_moving_frame(const DensitySeries& field, std::span<const double> x_frame_m);

/// to_moving_frame with the centre of mass, x_frame = x_com. Requires x_com_m.
DensitySeries to_comoving_frame(const DensitySeries& field);

/// The origin of a frame moving at a constant speed, x_frame = v t, one value per row.
/// Requires time_s.
std::vector<double> constant_speed_frame(const DensitySeries& field, double speed_m_s);

}  // namespace granpipe::render
