#include "run/figures.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "io/csv_state.hpp"
#include "render/density_profile_plot.hpp"
#include "render/energy_history_plot.hpp"
#include "render/pipe_movie.hpp"
#include "render/pipe_snapshot.hpp"
#include "render/spacetime_diagram.hpp"
#include "run/analysis_figures.hpp"
#include "run/figure_directory.hpp"
#include "run/run_data.hpp"
#include "run/run_files.hpp"

namespace granpipe {

namespace fs = std::filesystem;

namespace {

constexpr const char* kMovie = "flow.mp4";

/// Snapshots worth a figure: the first, the last, and up to four evenly spaced between.
std::vector<SnapshotFile> chosen_snapshots(const std::vector<SnapshotFile>& all) {
    constexpr std::size_t kMax = 6;
    if (all.size() <= kMax) return all;
    std::vector<SnapshotFile> out;
    for (std::size_t k = 0; k < kMax; ++k) out.push_back(all[k * (all.size() - 1) / (kMax - 1)]);
    return out;
}

/// A number of the analysis, if it is finite.
std::optional<double> finite(std::optional<double> v) {
    return v && std::isfinite(*v) ? v : std::nullopt;
}

std::optional<std::int64_t> transition_of(const FigureRequest& request) {
    if (request.transition_step) return request.transition_step;
    if (request.analysis == nullptr || !request.analysis->transition.available())
        return std::nullopt;
    return request.analysis->transition->peak_step;
}

/// The newest write of anything a figure is drawn from: the tables, the configuration,
/// the analysis, the snapshots (and their directory, which a removal touches).
fs::file_time_type newest_input(const RunData& run, const std::vector<SnapshotFile>& snaps) {
    fs::file_time_type newest = fs::file_time_type::min();
    auto consider = [&](const fs::path& p) {
        std::error_code ec;
        const auto t = fs::last_write_time(p, ec);
        if (!ec) newest = std::max(newest, t);
    };
    for (const char* f :
         {run_files::kConfig, run_files::kEnergies, run_files::kDensity, run_files::kProfile,
          run_files::kWindows, run_files::kFinal, run_files::kAnalysis, run_files::kSnapshots})
        consider(run.directory / f);
    for (const SnapshotFile& s : snaps) consider(s.path);
    return newest;
}

/// Figures of the old set not drawn again that are still current: drawn (in another
/// format, or the movie) after the last change to their inputs.
std::vector<std::string> still_current(const FigureDirectory& figures,
                                       const std::vector<fs::path>& drawn,
                                       fs::file_time_type inputs) {
    std::vector<std::string> keep;
    for (const std::string& name : figures.previous_figures()) {
        const bool redrawn = std::any_of(drawn.begin(), drawn.end(),
                                         [&](const fs::path& p) { return p.filename() == name; });
        std::error_code ec;
        const auto made = fs::last_write_time(figures.final_dir() / name, ec);
        if (!redrawn && !ec && made >= inputs) keep.push_back(name);
    }
    return keep;
}

struct Drawing {
    const RunData& run;
    const FigureRequest& request;
    fs::path out;
    std::vector<fs::path> written;

    fs::path file(const std::string& stem) {
        written.push_back(out / (stem + "." + request.format));
        return written.back();
    }
};

void draw_energy(Drawing& d) {
    const Config& c = d.run.config;
    const EnergySeries e = read_energies(d.run);
    render::EnergyHistory h;
    h.step = e.step;
    h.kinetic_J = e.e_kin;
    h.rotational_J = e.e_rot;
    h.total_grain_mass_kg = d.run.total_grain_mass_kg;
    h.gravity_m_s2 = c.integration.gravity_m_s2;
    h.dt_s = c.integration.dt_s;
    h.transition_step = transition_of(d.request);
    render::EnergyPlotOptions eo;
    eo.title = fmt::format("Energy history: {} (N = {}, seed {})", c.scenario.name, c.grains.count,
                           c.scenario.seed);
    render::render_energy_history(h, d.file("energy"), eo);
}

void draw_density(Drawing& d) {
    const DensitySeries field = read_density(d.run);
    if (field.step.size() < 2) return;
    render::SpaceTimeOptions so;
    so.length_unit_m = d.run.config.grains.radius_m;
    render::render_spacetime_lab(field, d.file("spacetime_lab"), so);
    const MovingFrameChoice frame = moving_frame_for(d.request.analysis);
    so.title = frame.title;
    so.subtitle = frame.subtitle;
    if (frame.speed_m_s) {
        render::render_spacetime_moving(field, *frame.speed_m_s, d.file("spacetime_comoving"), so);
    } else {
        render::render_spacetime_comoving(field, d.file("spacetime_comoving"), so);
    }
    render::DensityProfileOptions po;
    render::render_density_profile(field, field.step.size() - 1, d.file("density_profile_final"),
                                   po);
}

/// One colour scale for every drawing of the grains in this run.
render::SpeedScale run_speed_scale(const std::vector<SnapshotFile>& snaps) {
    render::SpeedScale moving;
    for (const SnapshotFile& s : snaps)
        moving = render::widen_speed_range(moving, read_state_csv(s.path));
    return render::speed_scale_from_range(moving);
}

void draw_grains(Drawing& d, const std::vector<SnapshotFile>& snaps) {
    if (snaps.empty()) return;
    const Config& c = d.run.config;
    const render::PipeGeometry pipe{c.pipe.length_m, c.pipe.width_m};
    const double dt = c.integration.dt_s;
    const render::SpeedScale speed = run_speed_scale(snaps);
    for (const SnapshotFile& s : chosen_snapshots(snaps)) {
        render::SnapshotOptions o;
        o.speed = speed;
        o.time_s = static_cast<double>(s.step) * dt;
        render::render_pipe_snapshot(read_state_csv(s.path), s.step, pipe,
                                     d.file(fmt::format("snapshot_{:010d}", s.step)), o);
    }
    render::EnlargementOptions eo;
    eo.speed = speed;
    eo.time_s = static_cast<double>(snaps.back().step) * dt;
    render::render_pipe_enlargement(read_state_csv(snaps.back().path), snaps.back().step, pipe, 0.0,
                                    40.0 * c.grains.radius_m, d.file("enlargement"), eo);
    if (d.request.movie && snaps.size() >= 2) {
        std::vector<render::MovieFrame> frames;
        for (const SnapshotFile& s : snaps)
            frames.push_back({read_state_csv(s.path), s.step, static_cast<double>(s.step) * dt});
        render::MovieOptions mo;
        mo.snapshot.speed = speed;
        d.written.push_back(d.out / kMovie);
        render::render_pipe_movie(frames, pipe, d.written.back(), mo);
    }
}

}  // namespace

MovingFrameChoice moving_frame_for(const AnalysisReport* analysis) {
    MovingFrameChoice f;
    const PlugsSection* plugs = analysis ? analysis->plugs.get() : nullptr;
    const auto pattern = finite(plugs ? plugs->velocity.pattern_m_s.median : std::nullopt);
    const auto com = finite(plugs ? std::optional(plugs->velocity.com_m_s) : std::nullopt);
    if (pattern) {
        f.speed_m_s = *pattern;
        f.title = fmt::format(
            "Density along the pipe, frame moving with the dense bands at {:.3g} m/s", *pattern);
        f.subtitle = "v = the bands' measured speed (analysis.json, plugs.velocity.pattern_m_s)";
        if (com) f.subtitle += fmt::format("; centre of mass {:.3g} m/s", *com);
        return f;
    }
    f.title = "Density along the pipe, frame co-moving with the centre of mass";
    f.subtitle =
        analysis == nullptr
            ? "without the analysis (analysis.json) the speed of the dense bands is unknown"
            : "analysis.json has no speed of the dense bands (plugs.velocity.pattern_m_s)";
    return f;
}

bool figures_built() {
    return true;
}

void require_figure_tools(const FigureRequest& request) {
    if (request.movie) render::require_ffmpeg();
}

std::vector<fs::path> make_figures(const fs::path& run_dir, const FigureRequest& request) {
    const RunData run = open_run(run_dir);
    require_figure_tools(request);  // before anything is drawn
    FigureDirectory figures(run_dir);
    Drawing d{run, request, figures.staging(), {}};
    const std::vector<SnapshotFile> snaps = list_snapshots(run);
    draw_energy(d);
    draw_density(d);
    draw_grains(d, snaps);
    if (request.analysis) {
        const auto more =
            make_analysis_figures(figures.staging(), *request.analysis, request.format);
        d.written.insert(d.written.end(), more.begin(), more.end());
    }
    const auto keep = still_current(figures, d.written, newest_input(run, snaps));
    return figures.commit(d.written, keep);
}

}  // namespace granpipe
