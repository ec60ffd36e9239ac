// Reading a run directory back: the resolved scenario, the energy history, the density
// field and the snapshots, for `granpipe plot` and `granpipe analyze`.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "io/csv_table.hpp"
#include "observe/density_series.hpp"
#include "scenario/config.hpp"
#include "state/particle_table.hpp"

namespace granpipe {

struct EnergySeries {
    std::vector<std::int64_t> step;
    std::vector<double> time_s, e_kin, e_rot, e_axial, e_transverse;  ///< J
};

struct SnapshotFile {
    std::int64_t step = 0;
    std::filesystem::path path;
};

struct RunData {
    std::filesystem::path directory;
    Config config;
    double total_grain_mass_kg = 0.0;  ///< from summary.json, else from final.csv
};

/// Mean and mean square radius of the mobile grains (m, m^2).
struct RadiusMoments {
    double mean_m = 0.0;
    double mean_square_m2 = 0.0;
};

/// A table of a run is well formed if every value is finite and its step column rises
/// strictly; throws InputError naming the file and line otherwise (line 1 is the header:
/// the samplers write no comment or blank lines).
void require_well_formed(const NumericTable& table, const std::filesystem::path& file,
                         std::size_t step_column);

/// Throws InputError naming the file when the directory is not a run directory.
RunData open_run(const std::filesystem::path& dir);
EnergySeries read_energies(const RunData& run);
DensitySeries read_density(const RunData& run);
/// The grains' radius moments from final.csv if it exists, else from the configured
/// distribution (a Gaussian truncated at 3 sigma has variance 0.9733 sigma^2).
RadiusMoments grain_radius_moments(const RunData& run);
/// Snapshot files in step order (may be empty).
std::vector<SnapshotFile> list_snapshots(const RunData& run);

}  // namespace granpipe
