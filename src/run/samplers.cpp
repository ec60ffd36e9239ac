#include "run/samplers.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "observe/energies.hpp"
#include "run/run_files.hpp"
#include "run/schedule.hpp"

namespace granpipe {

namespace {

std::vector<std::string> energy_columns() {
    return {"step", "time", "e_kin", "e_rot", "e_kin_axial", "e_kin_transverse"};
}

std::vector<std::string> density_columns(int bins) {
    std::vector<std::string> c{"step", "time", "x_com"};
    for (int b = 0; b < bins; ++b) c.push_back(fmt::format("phi_{}", b));
    return c;
}

std::vector<std::string> profile_columns() {
    std::vector<std::string> c{"step", "time"};
    for (int b = 0; b < Samplers::kProfileBins; ++b) c.push_back(fmt::format("vx_{}", b));
    for (int b = 0; b < Samplers::kProfileBins; ++b) c.push_back(fmt::format("n_{}", b));
    return c;
}

std::vector<std::string> window_columns() {
    std::vector<std::string> c{"step", "time"};
    for (int w = 0; w < Samplers::kWindows; ++w) c.push_back(fmt::format("count_{}", w));
    return c;
}

CsvTableWriter open_table(const std::filesystem::path& path, std::vector<std::string> columns,
                          std::optional<std::int64_t> resume_step) {
    if (resume_step) return CsvTableWriter::resume(path, std::move(columns), *resume_step);
    return CsvTableWriter(path, std::move(columns));
}

}  // namespace

double free_width_m(const Config& c) {
    return c.pipe.wall == WallKind::Rough ? c.pipe.width_m - 2.0 * c.pipe.wall_radius_m
                                          : c.pipe.width_m;
}

Samplers::Samplers(const std::filesystem::path& dir, const Config& config,
                   std::optional<std::int64_t> resume_step)
    : config_(config),
      bins_(make_density_bins(config.pipe.length_m, config.output.density_bin_m,
                              free_width_m(config))),
      y_lo_(0.5 * (config.pipe.width_m - free_width_m(config))),
      y_hi_(config.pipe.width_m - y_lo_),
      window_length_(window_length_m(config)),
      energies_(open_table(dir / run_files::kEnergies, energy_columns(), resume_step)),
      density_(open_table(dir / run_files::kDensity, density_columns(bins_.bins), resume_step)),
      profile_(open_table(dir / run_files::kProfile, profile_columns(), resume_step)),
      windows_(open_table(dir / run_files::kWindows, window_columns(), resume_step)) {
    row_.reserve(static_cast<std::size_t>(bins_.bins) + 3);
}

void Samplers::sample(const Simulation& sim) {
    const std::int64_t s = sim.step_count();
    if (s % config_.output.energies_every == 0) sample_energies(sim);
    if (s % config_.output.density_every == 0) {
        sample_density(sim);
        sample_profile(sim);
    }
    if (s % kWindowEvery == 0) sample_windows(sim);
}

std::int64_t Samplers::next_due(std::int64_t step) const {
    return std::min({next_multiple(step, config_.output.energies_every),
                     next_multiple(step, config_.output.density_every),
                     next_multiple(step, kWindowEvery)});
}

void Samplers::sample_energies(const Simulation& sim) {
    const Energies e = compute_energies(sim.particles());
    last_e_kin_ = e.kinetic;
    energies_.add_row(
        {sim.step_count(), sim.time_s(), e.kinetic, e.rotational, e.axial, e.transverse});
}

void Samplers::sample_density(const Simulation& sim) {
    area_fraction(sim.particles(), bins_, phi_);
    row_.assign({static_cast<double>(sim.step_count()), sim.time_s(),
                 centre_of_mass_x(sim.particles(), config_.pipe.length_m)});
    row_.insert(row_.end(), phi_.begin(), phi_.end());
    density_.add_row(row_);
}

void Samplers::sample_profile(const Simulation& sim) {
    const Particles& p = sim.particles();
    double sum[kProfileBins] = {}, count[kProfileBins] = {};
    const double h = (y_hi_ - y_lo_) / kProfileBins;
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        int b = static_cast<int>(std::floor((p.y[i] - y_lo_) / h));
        b = b < 0 ? 0 : (b >= kProfileBins ? kProfileBins - 1 : b);
        sum[b] += p.vx[i];
        count[b] += 1.0;
    }
    row_.assign({static_cast<double>(sim.step_count()), sim.time_s()});
    for (int b = 0; b < kProfileBins; ++b) row_.push_back(count[b] > 0 ? sum[b] / count[b] : 0.0);
    for (int b = 0; b < kProfileBins; ++b) row_.push_back(count[b]);
    profile_.add_row(row_);
}

void Samplers::sample_windows(const Simulation& sim) {
    const Particles& p = sim.particles();
    const double L = config_.pipe.length_m;
    double count[kWindows] = {};
    for (std::size_t i = 0; i < p.n_grains; ++i) {
        const double x = p.x[i] - L * std::floor(p.x[i] / L);
        for (int w = 0; w < kWindows; ++w) {
            const double start = L * (2 * w + 1) / (2.0 * kWindows);
            if (x >= start && x < start + window_length_) count[w] += 1.0;
        }
    }
    row_.assign({static_cast<double>(sim.step_count()), sim.time_s()});
    row_.insert(row_.end(), count, count + kWindows);
    windows_.add_row(row_);
}

void Samplers::flush() {
    energies_.flush();
    density_.flush();
    profile_.flush();
    windows_.flush();
}

void Samplers::finish() {
    energies_.finish();
    density_.finish();
    profile_.finish();
    windows_.finish();
}

}  // namespace granpipe
