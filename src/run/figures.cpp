#include "run/figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>

#include "io/csv_state.hpp"
#include "render/density_profile_plot.hpp"
#include "render/energy_history_plot.hpp"
#include "render/pipe_movie.hpp"
#include "render/pipe_snapshot.hpp"
#include "render/spacetime_diagram.hpp"
#include "run/run_data.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

/// Snapshots worth a figure: the first, the last, and up to four evenly spaced between.
std::vector<SnapshotFile> chosen_snapshots(const std::vector<SnapshotFile>& all) {
    constexpr std::size_t kMax = 6;
    if (all.size() <= kMax) return all;
    std::vector<SnapshotFile> out;
    for (std::size_t k = 0; k < kMax; ++k) out.push_back(all[k * (all.size() - 1) / (kMax - 1)]);
    return out;
}

std::optional<std::int64_t> transition_from_analysis(const fs::path& dir) {
    std::ifstream in(dir / run_files::kAnalysis);
    if (!in) return std::nullopt;
    const auto j = nlohmann::json::parse(in, nullptr, false);
    if (j.is_discarded()) return std::nullopt;
    const auto* t = j.contains("transition") ? &j["transition"] : nullptr;
    if (t && t->contains("peak_step") && (*t)["peak_step"].is_number()) {
        return (*t)["peak_step"].get<std::int64_t>();
    }
    return std::nullopt;
}

}  // namespace

std::vector<fs::path> make_figures(const fs::path& run_dir, const FigureRequest& request) {
    const RunData run = open_run(run_dir);
    const Config& c = run.config;
    const fs::path out = run_dir / run_files::kFigures;
    fs::create_directories(out);
    const std::string ext = "." + request.format;
    std::vector<fs::path> written;
    auto file = [&](const std::string& stem) {
        written.push_back(out / (stem + ext));
        return written.back();
    };

    const EnergySeries e = read_energies(run);
    render::EnergyHistory h;
    h.step = e.step;
    h.kinetic_J = e.e_kin;
    h.rotational_J = e.e_rot;
    h.total_grain_mass_kg = run.total_grain_mass_kg;
    h.gravity_m_s2 = c.integration.gravity_m_s2;
    h.dt_s = c.integration.dt_s;
    h.transition_step =
        request.transition_step ? request.transition_step : transition_from_analysis(run_dir);
    render::EnergyPlotOptions eo;
    eo.title = fmt::format("Energy history: {} (N = {}, seed {})", c.scenario.name, c.grains.count,
                           c.scenario.seed);
    render::render_energy_history(h, file("energy"), eo);

    const DensitySeries d = read_density(run);
    if (d.step.size() >= 2) {
        const DensitySeries& field = d;
        render::SpaceTimeOptions so;
        so.length_unit_m = c.grains.radius_m;
        render::render_spacetime_lab(field, file("spacetime_lab"), so);
        render::render_spacetime_comoving(field, file("spacetime_comoving"), so);
        render::DensityProfileOptions po;
        render::render_density_profile(field, field.step.size() - 1, file("density_profile_final"),
                                       po);
    }

    const render::PipeGeometry pipe{c.pipe.length_m, c.pipe.width_m};
    const std::vector<SnapshotFile> snaps = list_snapshots(run);
    for (const SnapshotFile& s : chosen_snapshots(snaps)) {
        const ParticleTable t = read_state_csv(s.path);
        render::render_pipe_snapshot(t, s.step, pipe,
                                     file(fmt::format("snapshot_{:010d}", s.step)));
    }
    if (!snaps.empty()) {
        const ParticleTable last = read_state_csv(snaps.back().path);
        const double R = c.grains.radius_m;
        render::render_pipe_enlargement(last, snaps.back().step, pipe, 0.0, 40.0 * R,
                                        file("enlargement"));
    }
    if (request.movie && snaps.size() >= 2) {
        std::vector<render::MovieFrame> frames;
        for (const SnapshotFile& s : snaps) frames.push_back({read_state_csv(s.path), s.step});
        written.push_back(out / "flow.mp4");
        render::render_pipe_movie(frames, pipe, written.back());
    }
    return written;
}

}  // namespace granpipe
