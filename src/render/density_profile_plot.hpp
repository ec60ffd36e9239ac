// The area fraction along the pipe for one sample of a DensitySeries, phi(x), with
// its mean dashed: one row of the space-time diagram as a curve.
#pragma once

#include <cstddef>
#include <filesystem>

#include "render/moving_frame.hpp"

namespace granpipe::render {

struct DensityProfileOptions {
    double phi_max = 0.9;
    double width_pt = 720.0;
    double height_pt = 300.0;
    double png_pixels_per_point = 2.0;
};

/// Plots row `row` of `field`; throws std::out_of_range for a row past the end.
void render_density_profile(const DensitySeries& field, std::size_t row,
                            const std::filesystem::path& path,
                            const DensityProfileOptions& options = {});

}  // namespace granpipe::render
