#include "run/trajectories.hpp"

#include <cstdlib>

#include "run/run_files.hpp"
#include "setup/system_builder.hpp"

namespace granpipe {

namespace {

bool writes(const Config& config, std::string_view format) {
    const std::string& f = config.output.trajectory_format;
    if (f == format || f == "all") return true;
    return f == "both" && (format == "vtk" || format == "lammps");
}

std::filesystem::path h5md_file(const std::filesystem::path& dir) {
    return dir / run_files::kTrajectory / "trajectory.h5";
}

H5mdOptions h5md_options() {
    H5mdOptions options;
    options.creator_version = GRANPIPE_VERSION;
    const char* user = std::getenv("USER");
    options.author = user && *user ? user : "unknown";
    return options;
}

}  // namespace

TrajectoriesResume Trajectories::prepare_resume(const std::filesystem::path& dir,
                                                const Config& config, std::int64_t step) {
    const int every = config.output.trajectory_every;
    TrajectoriesResume plan;
    if (every > 0 && writes(config, "h5md"))
        plan.h5md = H5mdTrajectoryWriter::prepare_resume(h5md_file(dir), step, step - step % every);
    return plan;
}

Trajectories::Trajectories(const std::filesystem::path& dir, const Config& config,
                           std::optional<std::int64_t> resume_step,
                           std::optional<TrajectoriesResume> prepared)
    : every_(config.output.trajectory_every),
      length_m_(config.pipe.length_m),
      width_m_(config.pipe.width_m) {
    if (every_ <= 0) return;
    const std::filesystem::path out = dir / run_files::kTrajectory;
    std::filesystem::create_directories(out);
    if (writes(config, "vtk")) {
        vtk_ = std::make_unique<VtkTrajectoryWriter>(
            resume_step ? VtkTrajectoryWriter::resume(out, "trajectory", *resume_step)
                        : VtkTrajectoryWriter(out, "trajectory"));
    }
    if (writes(config, "lammps")) {
        const auto file = out / "trajectory.lammpstrj";
        dump_ = std::make_unique<LammpsDumpWriter>(
            resume_step ? LammpsDumpWriter::resume(file, *resume_step) : LammpsDumpWriter(file));
    }
    if (writes(config, "h5md")) {
        if (resume_step) {
            if (!prepared || !prepared->h5md) prepared = prepare_resume(dir, config, *resume_step);
            h5md_ = std::make_unique<H5mdTrajectoryWriter>(
                H5mdTrajectoryWriter::resume(*prepared->h5md, h5md_options()));
        } else {
            h5md_ = std::make_unique<H5mdTrajectoryWriter>(
                h5md_file(dir), H5mdBox{length_m_, width_m_}, h5md_options());
        }
    }
}

Trajectories::~Trajectories() = default;

void Trajectories::record(const Simulation& sim) {
    if (every_ <= 0 || sim.step_count() % every_ != 0) return;
    const Particles& p = sim.particles();
    const ParticleTable table = particles_to_table(p, length_m_);
    ids_.resize(p.n_local());  // the table lists grains by identity, then the walls
    for (std::size_t k = 0; k < p.n_local(); ++k) ids_[k] = static_cast<std::uint32_t>(k);
    if (vtk_) vtk_->write_frame(sim.step_count(), sim.time_s(), table, ids_);
    if (dump_) dump_->write_frame(sim.step_count(), table, ids_, 0.0, length_m_, 0.0, width_m_);
    if (h5md_) h5md_->write_frame(sim.step_count(), sim.time_s(), table, ids_);
}

void Trajectories::flush() {
    // The VTK and dump writers make each frame durable as it is written (the dump is
    // flushed per frame, each .vtp and the .pvd are renamed into place); the H5MD file is
    // flushed per frame and fsynced here.
    if (h5md_) h5md_->flush();
}

void Trajectories::finish() {
    if (vtk_) vtk_->finish();
    if (dump_) dump_->finish();
    if (h5md_) h5md_->finish();
}

}  // namespace granpipe
