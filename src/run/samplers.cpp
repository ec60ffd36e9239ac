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

/// The step of the last row a table written every `every` steps holds at `step`.
std::int64_t last_row_at(std::int64_t step, std::int64_t every) {
    return step - step % every;
}

}  // namespace

double free_width_m(const Config& c) {
    return c.pipe.wall == WallKind::Rough ? c.pipe.width_m - 2.0 * c.pipe.wall_radius_m
                                          : c.pipe.width_m;
}

SamplerResume Samplers::prepare_resume(const std::filesystem::path& dir, const Config& config,
                                       std::int64_t step) {
    const auto& o = config.output;
    const DensityBins bins =
        make_density_bins(config.pipe.length_m, o.density_bin_m, free_width_m(config));
    auto table = [&](const char* name, std::vector<std::string> columns, std::int64_t every) {
        return CsvTableWriter::prepare_resume(dir / name, std::move(columns), step,
                                              last_row_at(step, every));
    };
    return {table(run_files::kEnergies, energy_columns(), o.energies_every),
            table(run_files::kDensity, density_columns(bins.bins), o.density_every),
            table(run_files::kProfile, profile_columns(), o.density_every),
            table(run_files::kWindows, window_columns(), kWindowEvery)};
}

Samplers::Samplers(const std::filesystem::path& dir, const Config& config)
    : Samplers(config, CsvTableWriter(dir / run_files::kEnergies, energy_columns()),
               CsvTableWriter(dir / run_files::kDensity,
                              density_columns(make_density_bins(config.pipe.length_m,
                                                                config.output.density_bin_m,
                                                                free_width_m(config))
                                                  .bins)),
               CsvTableWriter(dir / run_files::kProfile, profile_columns()),
               CsvTableWriter(dir / run_files::kWindows, window_columns())) {}

Samplers::Samplers(const Config& config, SamplerResume resume)
    : Samplers(config, CsvTableWriter::resume(std::move(resume.energies)),
               CsvTableWriter::resume(std::move(resume.density)),
               CsvTableWriter::resume(std::move(resume.profile)),
               CsvTableWriter::resume(std::move(resume.windows))) {}

Samplers::Samplers(const std::filesystem::path& dir, const Config& config,
                   std::optional<std::int64_t> resume_step)
    : Samplers(resume_step ? Samplers(config, prepare_resume(dir, config, *resume_step))
                           : Samplers(dir, config)) {}

Samplers::Samplers(const Config& config, CsvTableWriter energies, CsvTableWriter density,
                   CsvTableWriter profile, CsvTableWriter windows)
    : config_(config),
      bins_(make_density_bins(config.pipe.length_m, config.output.density_bin_m,
                              free_width_m(config))),
      y_lo_(0.5 * (config.pipe.width_m - free_width_m(config))),
      y_hi_(config.pipe.width_m - y_lo_),
      window_length_(window_length_m(config)),
      energies_(std::move(energies)),
      density_(std::move(density)),
      profile_(std::move(profile)),
      windows_(std::move(windows)) {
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

void Samplers::mark() {
    for (CsvTableWriter* t : {&energies_, &density_, &profile_, &windows_}) t->mark();
}

void Samplers::rollback() {
    for (CsvTableWriter* t : {&energies_, &density_, &profile_, &windows_}) t->rollback();
}

void Samplers::finish() {
    energies_.finish();
    density_.finish();
    profile_.finish();
    windows_.finish();
}

}  // namespace granpipe
