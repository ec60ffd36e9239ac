#include "run/trajectories.hpp"

#include "run/run_files.hpp"
#include "setup/system_builder.hpp"

namespace granpipe {

Trajectories::Trajectories(const std::filesystem::path& dir, const Config& config,
                           std::optional<std::int64_t> resume_step)
    : every_(config.output.trajectory_every),
      length_m_(config.pipe.length_m),
      width_m_(config.pipe.width_m) {
    if (every_ <= 0) return;
    const std::filesystem::path out = dir / run_files::kTrajectory;
    std::filesystem::create_directories(out);
    const std::string& format = config.output.trajectory_format;
    if (format == "vtk" || format == "both") {
        vtk_ = std::make_unique<VtkTrajectoryWriter>(
            resume_step ? VtkTrajectoryWriter::resume(out, "trajectory", *resume_step)
                        : VtkTrajectoryWriter(out, "trajectory"));
    }
    if (format == "lammps" || format == "both") {
        const auto file = out / "trajectory.lammpstrj";
        dump_ = std::make_unique<LammpsDumpWriter>(
            resume_step ? LammpsDumpWriter::resume(file, *resume_step) : LammpsDumpWriter(file));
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
}

void Trajectories::flush() {
    // Both writers make each frame durable as it is written (the dump is flushed per
    // frame, each .vtp and the .pvd are renamed into place); nothing is pending.
}

void Trajectories::finish() {
    if (vtk_) vtk_->finish();
    if (dump_) dump_->finish();
}

}  // namespace granpipe
