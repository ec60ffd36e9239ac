// Trajectory frames for ParaView (trajectory.pvd, binary .vtp frames, the walls once) and
// OVITO (the LAMMPS dump trajectory.lammpstrj), written every output.trajectory_every
// steps into trajectory/ (off when 0), in output.trajectory_format: "vtk" (the default),
// "lammps" or "both". docs/trajectories.md.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "engine/simulation.hpp"
#include "io/lammps_dump.hpp"
#include "io/vtk_trajectory.hpp"
#include "run/schedule.hpp"
#include "scenario/config.hpp"

namespace granpipe {

class Trajectories {
  public:
    Trajectories(const std::filesystem::path& dir, const Config& config,
                 std::optional<std::int64_t> resume_step);
    ~Trajectories();
    void record(const Simulation& sim);
    /// The first step after `step` at which record() writes a frame.
    std::int64_t next_due(std::int64_t step) const { return next_multiple(step, every_); }
    void flush();
    void finish();

  private:
    int every_;
    double length_m_, width_m_;
    std::unique_ptr<VtkTrajectoryWriter> vtk_;
    std::unique_ptr<LammpsDumpWriter> dump_;
    std::vector<std::uint32_t> ids_;
};

}  // namespace granpipe
