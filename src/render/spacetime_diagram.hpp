// The space-time diagram of the density, like the paper's Fig. 4: one row per sample
// (time upward), the pipe axis across (gravity to the right), grey level = area
// fraction on a fixed scale, dark = dense. In the lab frame plugs drift with the
// flow; in the frame co-moving with the centre of mass they stand upright.
#pragma once

#include <filesystem>
#include <string>

#include "render/density_field.hpp"

namespace granpipe::render {

struct SpaceTimeOptions {
    double phi_max = 0.9;                ///< area fraction drawn black (fixed scale, from 0)
    double length_unit_m = 0.0;          ///< > 0: x axis in units of this length (e.g. R)
    std::string length_unit_name = "R";  ///< label of that unit
    std::string title;                   ///< empty: a default naming the frame
    double width_pt = 760.0;
    double height_pt = 520.0;
    double png_pixels_per_point = 2.0;
};

/// Lab frame: x from 0 to L.
void render_spacetime_lab(const DensityField& field, const std::filesystem::path& path,
                          const SpaceTimeOptions& options = {});

/// Co-moving frame: each row shifted by its x_com (see to_comoving_frame); x - x_com
/// from -L/2 to L/2. Requires field.x_com_m.
void render_spacetime_comoving(const DensityField& field, const std::filesystem::path& path,
                               const SpaceTimeOptions& options = {});

}  // namespace granpipe::render
