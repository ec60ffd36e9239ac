// The in-memory density field the engine records (file reading lives in io/): every K
// steps a profile of area fractions phi[b], b = 0..nb-1, in bins of width w along the
// periodic pipe of length L = nb w (bin b covers [b w, (b+1) w)), with the step, the time
// and the centre-of-mass position of that sample.
#pragma once

#include <cstdint>
#include <vector>

namespace granpipe::analysis {

struct DensityField {
    double bin_width_m = 0.0;                ///< w, in m
    std::vector<std::int64_t> step;          ///< integration step of each sample
    std::vector<double> time_s;              ///< time of each sample, in s
    std::vector<double> x_com_m;             ///< centre-of-mass axial position, in m
    std::vector<std::vector<double>> phi;    ///< phi[sample][bin], area fraction (1)

    std::size_t n_samples() const { return phi.size(); }
    std::size_t n_bins() const { return phi.empty() ? 0 : phi.front().size(); }
    double pipe_length_m() const { return bin_width_m * static_cast<double>(n_bins()); }
};

}  // namespace granpipe::analysis
