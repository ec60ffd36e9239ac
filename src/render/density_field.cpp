#include "render/density_field.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace granpipe::render {

void validate(const DensityField& field) {
    if (!(field.pipe_length_m > 0.0) || !(field.bin_width_m > 0.0)) {
        throw std::invalid_argument("density field: pipe length and bin width must be positive");
    }
    if (field.area_fraction.empty()) throw std::invalid_argument("density field: no rows");
    if (field.step.size() != field.area_fraction.size()) {
        throw std::invalid_argument(fmt::format("density field: {} steps for {} rows", field.step.size(),
                                                field.area_fraction.size()));
    }
    if (!field.x_com_m.empty() && field.x_com_m.size() != field.area_fraction.size()) {
        throw std::invalid_argument(fmt::format("density field: {} x_com values for {} rows",
                                                field.x_com_m.size(), field.area_fraction.size()));
    }
    const std::size_t bins = field.area_fraction.front().size();
    if (bins == 0) throw std::invalid_argument("density field: rows have no bins");
    for (std::size_t r = 0; r < field.area_fraction.size(); ++r) {
        if (field.area_fraction[r].size() != bins) {
            throw std::invalid_argument(fmt::format("density field: row {} has {} bins, row 0 has {}", r,
                                                    field.area_fraction[r].size(), bins));
        }
    }
}

DensityField to_comoving_frame(const DensityField& field) {
    validate(field);
    if (field.x_com_m.empty()) throw std::invalid_argument("co-moving frame: the field has no x_com_m");
    DensityField out = field;
    out.x_com_m.clear();
    const auto bins = static_cast<long long>(field.area_fraction.front().size());
    for (std::size_t r = 0; r < field.area_fraction.size(); ++r) {
        // Output bin j is centred at xi_j = -L/2 + (j + 1/2) w; it reads the lab bin
        // containing x = xi_j + x_com, i.e. index j + (x_com - L/2) / w, rounded.
        const double offset_bins = (field.x_com_m[r] - 0.5 * field.pipe_length_m) / field.bin_width_m;
        const auto shift = static_cast<long long>(std::llround(offset_bins));
        const auto& in = field.area_fraction[r];
        auto& row = out.area_fraction[r];
        for (long long j = 0; j < bins; ++j) {
            const long long k = ((j + shift) % bins + bins) % bins;
            row[static_cast<std::size_t>(j)] = in[static_cast<std::size_t>(k)];
        }
    }
    return out;
}

}  // namespace granpipe::render
