// A recorded density field: every K steps a profile of area fractions phi[b],
// b = 0..nb-1, in bins of width w along the periodic pipe of length L = nb w (bin b
// covers [b w, (b+1) w)), with the step, the time and the centre-of-mass position of
// each sample. The one in-memory form of density.csv, read by the analysis and drawn by
// the space-time diagrams.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace granpipe {

struct DensitySeries {
    double bin_width_m = 0.0;              ///< w (m)
    std::vector<std::int64_t> step;        ///< integration step of each sample
    std::vector<double> time_s;            ///< time of each sample (s)
    std::vector<double> x_com_m;           ///< centre of mass along x (m), unwrapped or not
    std::vector<std::vector<double>> phi;  ///< phi[sample][bin], area fraction

    std::size_t n_samples() const { return phi.size(); }
    std::size_t n_bins() const { return phi.empty() ? 0 : phi.front().size(); }
    double pipe_length_m() const { return bin_width_m * static_cast<double>(n_bins()); }
};

}  // namespace granpipe
