// The time series a run records, one sampler per file. Each row depends only on the
// state at its step (no accumulated state), so a resumed run writes the same rows.
#pragma once

#include <filesystem>
#include <optional>
#include <vector>

#include "engine/simulation.hpp"
#include "io/csv_table.hpp"
#include "observe/density_field.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// Free cross-section width of the pipe (m): between the wall grains' inner surfaces.
double free_width_m(const Config& config);

/// What a resume keeps of the four tables (read and checked; nothing written yet).
struct SamplerResume {
    CsvTableResume energies, density, profile, windows;
};

class Samplers {
  public:
    /// Reads and checks the tables in `dir` for a restart from the checkpoint at `step`:
    /// each must hold its rows up to its last sample at or before `step` (InputError
    /// otherwise). Writes nothing.
    static SamplerResume prepare_resume(const std::filesystem::path& dir, const Config& config,
                                        std::int64_t step);
    /// New tables in `dir`.
    Samplers(const std::filesystem::path& dir, const Config& config);
    /// The tables continued after the checkpoint's step.
    Samplers(const Config& config, SamplerResume resume);
    /// New tables, or (resume_step set) prepare_resume and the tables continued.
    Samplers(const std::filesystem::path& dir, const Config& config,
             std::optional<std::int64_t> resume_step);
    Samplers(Samplers&&) = default;
    /// Records whatever is due at the simulation's current step.
    void sample(const Simulation& sim);
    /// The first step after `step` at which sample() records something.
    std::int64_t next_due(std::int64_t step) const;
    /// Makes every row so far durable (before a checkpoint).
    void flush();
    /// The rows so far are of states found good (run/health_check.hpp).
    void mark();
    /// Drops the rows written since mark(): a blow-up was found after them.
    void rollback();
    /// Renames the tables into place (the run ends).
    void finish();
    /// The translational kinetic energy at the last energy row (J), for progress.
    double last_e_kin() const { return last_e_kin_; }

    static constexpr int kProfileBins = 12;  ///< bins across the pipe for profile.csv
    static constexpr int kWindows = 4;       ///< fixed windows for windows.csv
    static constexpr int kWindowEvery = 10;  ///< steps between windows.csv rows
    /// Length of each fixed window of windows.csv (m): 4 R.
    static double window_length_m(const Config& config) { return 4.0 * config.grains.radius_m; }

  private:
    Samplers(const Config& config, CsvTableWriter energies, CsvTableWriter density,
             CsvTableWriter profile, CsvTableWriter windows);
    void sample_energies(const Simulation& sim);
    void sample_density(const Simulation& sim);
    void sample_profile(const Simulation& sim);
    void sample_windows(const Simulation& sim);

    Config config_;
    DensityBins bins_;
    double y_lo_, y_hi_, window_length_;
    CsvTableWriter energies_, density_, profile_, windows_;
    std::vector<double> row_, phi_;
    double last_e_kin_ = 0.0;
};

}  // namespace granpipe
