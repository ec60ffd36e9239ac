#include "render/moving_frame.hpp"

#include <fmt/format.h>

#include <cmath>
#include <stdexcept>

namespace granpipe::render {

void validate(const DensitySeries& field) {
    if (!(field.pipe_length_m() > 0.0) || !(field.bin_width_m > 0.0)) {
        throw std::invalid_argument("density field: pipe length and bin width must be positive");
    }
    if (field.phi.empty()) throw std::invalid_argument("density field: no rows");
    if (field.step.size() != field.phi.size()) {
        throw std::invalid_argument(fmt::format("density field: {} steps for {} rows",
                                                field.step.size(), field.phi.size()));
    }
    if (!field.time_s.empty() && field.time_s.size() != field.phi.size()) {
        throw std::invalid_argument(fmt::format("density field: {} times for {} rows",
                                                field.time_s.size(), field.phi.size()));
    }
    if (!field.x_com_m.empty() && field.x_com_m.size() != field.phi.size()) {
        throw std::invalid_argument(fmt::format("density field: {} x_com values for {} rows",
                                                field.x_com_m.size(), field.phi.size()));
    }
    const std::size_t bins = field.phi.front().size();
    if (bins == 0) throw std::invalid_argument("density field: rows have no bins");
    for (std::size_t r = 0; r < field.phi.size(); ++r) {
        if (field.phi[r].size() != bins) {
            throw std::invalid_argument(fmt::format(
                "density field: row {} has {} bins, row 0 has {}", r, field.phi[r].size(), bins));
        }
    }
}

DensitySeries to_moving_frame(const DensitySeries& field, std::span<const double> x_frame_m) {
    validate(field);
    if (x_frame_m.size() != field.phi.size()) {
        throw std::invalid_argument(fmt::format("moving frame: {} positions for {} rows",
                                                x_frame_m.size(), field.phi.size()));
    }
    DensitySeries out = field;
    out.x_com_m.clear();
    const auto bins = static_cast<long long>(field.phi.front().size());
    for (std::size_t r = 0; r < field.phi.size(); ++r) {
        // Output bin j is centred at xi_j = -L/2 + (j + 1/2) w; it reads the lab bin
        // containing x = xi_j + x_frame, i.e. index j + (x_frame - L/2) / w, rounded.
        const double offset_bins = (x_frame_m[r] - 0.5 * field.pipe_length_m()) / field.bin_width_m;
        if (!std::isfinite(offset_bins))
            throw std::invalid_argument(fmt::format("moving frame: row {} has no position", r));
        const auto shift = static_cast<long long>(std::llround(std::fmod(offset_bins, bins)));
        const auto& in = field.phi[r];
        auto& row = out.phi[r];
        for (long long j = 0; j < bins; ++j) {
            const long long k = ((j + shift) % bins + bins) % bins;
            row[static_cast<std::size_t>(j)] = in[static_cast<std::size_t>(k)];
        }
    }
    return out;
}

DensitySeries to_comoving_frame(const DensitySeries& field) {
    validate(field);
    if (field.x_com_m.empty())
        throw std::invalid_argument("co-moving frame: the field has no x_com_m");
    return to_moving_frame(field, field.x_com_m);
}

std::vector<double> constant_speed_frame(const DensitySeries& field, double speed_m_s) {
    validate(field);
    if (field.time_s.empty())
        throw std::invalid_argument("moving frame: the field has no sample times");
    if (!std::isfinite(speed_m_s))
        throw std::invalid_argument("moving frame: the speed must be finite");
    std::vector<double> x;
    for (double t : field.time_s) x.push_back(speed_m_s * t);
    return x;
}

}  // namespace granpipe::render
