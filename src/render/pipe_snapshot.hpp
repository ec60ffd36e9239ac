// Drawings of the grains in the pipe: the whole periodic pipe folded into stacked
// strips (it is ~130 diameters long; the paper's Fig. 5 stacks such pictures of the pipe
// in time), and an enlargement of a short section like the paper's Fig. 3. Gravity
// points to the right (+x), y is up. Grains are discs coloured by axial speed vx with a
// radial line at their rotation angle; wall grains are grey. The figures of one run
// share one colour scale (SpeedScale), so a colour means the same speed in each.
#pragma once

#include <cstdint>
#include <filesystem>
#include <limits>

#include "state/particle_table.hpp"

namespace granpipe::render {

struct PipeGeometry {
    double length_m = 0.0;    ///< L, the period along x
    double diameter_m = 0.0;  ///< D, between the centre lines of the wall rows (y = 0, y = D)
};

/// Colour scale for vx, m/s. NaN bounds are taken from the moving grains.
struct SpeedScale {
    double min_m_s = std::numeric_limits<double>::quiet_NaN();
    double max_m_s = std::numeric_limits<double>::quiet_NaN();
};

struct SnapshotOptions {
    double strip_length_m = 0.0;  ///< length of pipe per strip; 0: L/6
    SpeedScale speed;
    double time_s = std::numeric_limits<double>::quiet_NaN();  ///< shown in the title if given
    double width_pt = 900.0;
    double png_pixels_per_point = 2.0;
};

struct EnlargementOptions {
    SpeedScale speed;
    double time_s = std::numeric_limits<double>::quiet_NaN();  ///< shown in the title if given
    double width_pt = 800.0;
    double png_pixels_per_point = 2.0;
};

/// The colour range a snapshot would use for these grains (moving ones only); a
/// movie fixes it over all frames.
SpeedScale speed_scale_of(const ParticleTable& particles, SpeedScale requested = {});

/// The range of vx of the moving grains of `particles` joined to `so_far` (NaN bounds:
/// nothing yet), to build one scale over many tables without holding them all.
SpeedScale widen_speed_range(SpeedScale so_far, const ParticleTable& particles);

/// The colour scale for moving grains spanning `moving` (NaN: none, then 0..1 m/s), the
/// bounds of `requested` that are not NaN taking precedence; an empty range is widened.
SpeedScale speed_scale_from_range(SpeedScale moving, SpeedScale requested = {});

/// The whole pipe at `step`, folded into strips of options.strip_length_m.
void render_pipe_snapshot(const ParticleTable& particles, std::int64_t step,
                          const PipeGeometry& pipe, const std::filesystem::path& path,
                          const SnapshotOptions& options = {});

/// The section x_min_m <= x <= x_max_m (periodic images included) at `step`.
void render_pipe_enlargement(const ParticleTable& particles, std::int64_t step,
                             const PipeGeometry& pipe, double x_min_m, double x_max_m,
                             const std::filesystem::path& path,
                             const EnlargementOptions& options = {});

}  // namespace granpipe::render
