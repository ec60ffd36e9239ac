#include "run/run_data.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/error.hpp"
#include "io/csv_state.hpp"
#include "io/csv_table.hpp"
#include "physics/grain_mass.hpp"
#include "run/run_files.hpp"
#include "run/summary_json.hpp"
#include "scenario/config_loader.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

std::size_t column(const NumericTable& t, const std::string& name, const fs::path& file) {
    const auto it = std::find(t.header.begin(), t.header.end(), name);
    if (it == t.header.end()) {
        throw InputError(fmt::format("{}: missing column '{}'", file.string(), name));
    }
    return static_cast<std::size_t>(it - t.header.begin());
}

double mass_from_final(const RunData& run) {
    const fs::path final_csv = run.directory / run_files::kFinal;
    if (!fs::exists(final_csv)) return 0.0;
    double m = 0.0;
    for (const auto& rec : read_state_csv(final_csv)) {
        if (rec.fixed) continue;
        const double rho = rec.density > 0.0 ? rec.density : run.config.grains.density_kg_m3;
        m += sphere_mass(rec.radius, rho);
    }
    return m;
}

}  // namespace

void require_well_formed(const NumericTable& t, const fs::path& file, std::size_t step_column) {
    for (std::size_t r = 0; r < t.rows.size(); ++r) {
        const std::size_t line = r + 2;
        for (std::size_t c = 0; c < t.rows[r].size(); ++c)
            if (!std::isfinite(t.rows[r][c]))
                throw InputError(fmt::format("{}:{}: column '{}': {} is not a finite number",
                                             file.string(), line, t.header[c], t.rows[r][c]));
        if (r > 0 && !(t.rows[r][step_column] > t.rows[r - 1][step_column]))
            throw InputError(fmt::format("{}:{}: step {} does not follow step {}", file.string(),
                                         line, t.rows[r][step_column], t.rows[r - 1][step_column]));
    }
}

RunData open_run(const fs::path& dir) {
    const fs::path config = dir / run_files::kConfig;
    if (!fs::is_directory(dir)) {
        throw InputError(fmt::format("{}: no such run directory", dir.string()));
    }
    if (!fs::exists(config)) {
        throw InputError(fmt::format("{}: not a granpipe run directory (no {})", dir.string(),
                                     run_files::kConfig));
    }
    RunData run;
    run.directory = dir;
    run.config = load_config_file(config);
    if (fs::exists(dir / run_files::kSummary))
        run.total_grain_mass_kg = read_run_summary(dir).total_grain_mass_kg;
    if (run.total_grain_mass_kg <= 0.0) run.total_grain_mass_kg = mass_from_final(run);
    return run;
}

EnergySeries read_energies(const RunData& run) {
    const fs::path file = run.directory / run_files::kEnergies;
    const NumericTable t = read_numeric_csv(file);
    const std::size_t cs = column(t, "step", file);
    require_well_formed(t, file, cs);
    const std::size_t ct = column(t, "time", file), ck = column(t, "e_kin", file),
                      cr = column(t, "e_rot", file), ca = column(t, "e_kin_axial", file),
                      cy = column(t, "e_kin_transverse", file);
    EnergySeries e;
    for (const auto& row : t.rows) {
        e.step.push_back(static_cast<std::int64_t>(std::llround(row[cs])));
        e.time_s.push_back(row[ct]);
        e.e_kin.push_back(row[ck]);
        e.e_rot.push_back(row[cr]);
        e.e_axial.push_back(row[ca]);
        e.e_transverse.push_back(row[cy]);
    }
    return e;
}

DensitySeries read_density(const RunData& run) {
    const fs::path file = run.directory / run_files::kDensity;
    const NumericTable t = read_numeric_csv(file);
    const std::size_t cs = column(t, "step", file);
    require_well_formed(t, file, cs);
    const std::size_t ct = column(t, "time", file), cx = column(t, "x_com", file),
                      first = column(t, "phi_0", file);
    DensitySeries d;
    const std::size_t bins = t.header.size() - first;
    d.bin_width_m = run.config.pipe.length_m / static_cast<double>(bins);
    for (const auto& row : t.rows) {
        d.step.push_back(static_cast<std::int64_t>(std::llround(row[cs])));
        d.time_s.push_back(row[ct]);
        d.x_com_m.push_back(row[cx]);
        d.phi.emplace_back(row.begin() + static_cast<std::ptrdiff_t>(first), row.end());
    }
    return d;
}

RadiusMoments grain_radius_moments(const RunData& run) {
    RadiusMoments m;
    const fs::path final_csv = run.directory / run_files::kFinal;
    std::size_t n = 0;
    if (fs::exists(final_csv)) {
        for (const auto& rec : read_state_csv(final_csv)) {
            if (rec.fixed) continue;
            m.mean_m += rec.radius;
            m.mean_square_m2 += rec.radius * rec.radius;
            ++n;
        }
    }
    if (n > 0) {
        m.mean_m /= static_cast<double>(n);
        m.mean_square_m2 /= static_cast<double>(n);
        return m;
    }
    const double r = run.config.grains.radius_m;
    const double sigma = run.config.grains.distribution == RadiusDistribution::Gaussian
                             ? run.config.grains.radius_sigma_rel * r
                             : 0.0;
    constexpr double kTruncatedVariance = 0.9733;  // of a normal truncated at +-3 sigma
    return {r, r * r + kTruncatedVariance * sigma * sigma};
}

std::vector<SnapshotFile> list_snapshots(const RunData& run) {
    std::vector<SnapshotFile> out;
    const fs::path dir = run.directory / run_files::kSnapshots;
    if (!fs::is_directory(dir)) return out;
    for (const auto& entry : fs::directory_iterator(dir)) {
        const std::string name = entry.path().filename().string();
        long long step = 0;
        if (std::sscanf(name.c_str(), "step_%lld.csv", &step) == 1 &&
            entry.path().extension() == ".csv") {
            out.push_back({step, entry.path()});
        }
    }
    std::sort(out.begin(), out.end(), [](auto& a, auto& b) { return a.step < b.step; });
    return out;
}

}  // namespace granpipe
