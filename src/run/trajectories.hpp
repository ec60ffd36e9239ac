// Trajectory frames for ParaView (trajectory.pvd, binary .vtp frames, the walls once),
// OVITO (the LAMMPS dump trajectory.lammpstrj) and analysis tools (the H5MD file
// trajectory.h5, HDF5), written every output.trajectory_every steps into trajectory/ (off
// when 0), in output.trajectory_format: "vtk" (the default), "lammps", "both" (vtk and
// lammps), "h5md" or "all" (the three). docs/trajectories.md.
#pragma once

#include <filesystem>
#include <memory>
#include <optional>

#include "engine/simulation.hpp"
#include "io/h5md_trajectory.hpp"
#include "io/lammps_dump.hpp"
#include "io/vtk_trajectory.hpp"
#include "run/schedule.hpp"
#include "scenario/config.hpp"

namespace granpipe {

/// What resuming the trajectories keeps of the files that a resume reads before it changes
/// anything (the H5MD file; the VTK frames and the dump are read when resumed).
struct TrajectoriesResume {
    std::optional<H5mdResume> h5md;
};

class Trajectories {
  public:
    /// New trajectories, or (`resume_step`) those of a run continued from its checkpoint
    /// at that step, from `prepared` when given (prepare_resume), else read now.
    Trajectories(const std::filesystem::path& dir, const Config& config,
                 std::optional<std::int64_t> resume_step,
                 std::optional<TrajectoriesResume> prepared = {});
    ~Trajectories();

    /// Reads and checks, writing nothing, what a resume from the checkpoint at `step` keeps
    /// of the H5MD file: every frame up to the last one due at or before `step`. Throws
    /// InputError naming the file if it is missing, damaged or lacks that frame.
    static TrajectoriesResume prepare_resume(const std::filesystem::path& dir, const Config& config,
                                             std::int64_t step);

    void record(const Simulation& sim);
    /// The first step after `step` at which record() writes a frame.
    std::int64_t next_due(std::int64_t step) const { return next_multiple(step, every_); }
    /// Makes every frame written so far durable (before a checkpoint).
    void flush();
    void finish();

  private:
    int every_;
    double length_m_, width_m_;
    std::unique_ptr<VtkTrajectoryWriter> vtk_;
    std::unique_ptr<LammpsDumpWriter> dump_;
    std::unique_ptr<H5mdTrajectoryWriter> h5md_;
    std::vector<std::uint32_t> ids_;
};

}  // namespace granpipe
