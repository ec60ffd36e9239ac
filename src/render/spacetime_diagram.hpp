// The space-time diagram of the density, like the paper's Fig. 5: one row per sample
// (time upward), the pipe axis across (gravity to the right), grey level = area
// fraction, dark = dense. The grey scale spans the run's own values (the pipe's area
// fraction lies between 0.5 and 0.75 almost everywhere, so a fixed 0-1 scale would leave
// the plugs barely darker than the flow between them). In the lab frame plugs drift with
// the flow; in a frame moving with them they stand upright.
#pragma once

#include <filesystem>
#include <limits>
#include <string>

#include "render/moving_frame.hpp"

namespace granpipe::render {

/// The area fractions drawn white and black; values beyond are drawn as the end colours
/// (the colour bar's triangles).
struct GreyScale {
    double phi_white = 0.0;
    double phi_black = 1.0;
};

struct SpaceTimeOptions {
    /// Area fraction drawn white and black; NaN: from the data (grey_scale_of).
    double phi_white = std::numeric_limits<double>::quiet_NaN();
    double phi_black = std::numeric_limits<double>::quiet_NaN();
    double length_unit_m = 0.0;          ///< > 0: x axis in units of this length (e.g. R)
    std::string length_unit_name = "R";  ///< label of that unit
    std::string title;                   ///< empty: a default naming the frame
    std::string subtitle;                ///< a smaller line under the title (e.g. why this frame)
    double width_pt = 760.0;
    double height_pt = 520.0;
    double png_pixels_per_point = 2.0;
};

/// Percentiles of all cells that the grey scale spans when it is taken from the data.
inline constexpr double kGreyWhitePercentile = 5.0;
inline constexpr double kGreyBlackPercentile = 99.5;

/// The scale a diagram of `field` uses: the options' bounds where given, else the
/// kGreyWhitePercentile-th and kGreyBlackPercentile-th percentiles of all finite cells
/// (at least 0.01 apart). Lab and moving frames of one field share it.
GreyScale grey_scale_of(const DensitySeries& field, const SpaceTimeOptions& options = {});

/// Lab frame: x from 0 to L.
void render_spacetime_lab(const DensitySeries& field, const std::filesystem::path& path,
                          const SpaceTimeOptions& options = {});

/// Co-moving frame: each row shifted by its x_com (see to_comoving_frame); x - x_com
/// from -L/2 to L/2. Requires field.x_com_m.
void render_spacetime_comoving(const DensitySeries& field, const std::filesystem::path& path,
                               const SpaceTimeOptions& options = {});

/// Frame moving at a constant speed (e.g. the measured speed of the dense bands): each
/// row shifted by v t (see constant_speed_frame); x - v t from -L/2 to L/2. Requires
/// field.time_s.
void render_spacetime_moving(const DensitySeries& field, double speed_m_s,
                             const std::filesystem::path& path,
                             const SpaceTimeOptions& options = {});

}  // namespace granpipe::render
