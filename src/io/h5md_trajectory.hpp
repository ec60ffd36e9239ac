// Trajectories for analysis tools: one HDF5 file in the H5MD 1.1 layout (h5py, any HDF5
// tool), written a frame at a time. The moving grains are
// /particles/grains, their position, velocity, omega and angle time-dependent elements
// (step, time, value; extensible along time); the fixed wall grains are /particles/walls,
// written once as time-independent datasets. Each frame is flushed to the file as it is
// written (HDF5's metadata included), so the file on disk holds every frame written so far.
// docs/trajectories.md documents the layout, the units and what a crash leaves.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>

#include "state/particle_table.hpp"

namespace granpipe {

/// What a file says about itself and how its chunks are stored.
struct H5mdOptions {
    std::string creator_version;  ///< /h5md/creator version (granpipe's)
    std::string author;           ///< /h5md/author name (who ran it)
    /// 0: chunks stored as they are; 1..9: the shuffle filter then deflate (gzip) at this
    /// level. Changes the bytes on disk only, never the values read back.
    int deflate_level = 0;
};

/// The periodic box of the pipe: [0, length_m) along x (periodic), [0, width_m) across y
/// (walls: boundary "none").
struct H5mdBox {
    double length_m = 0.0;
    double width_m = 0.0;
};

/// What resuming a trajectory keeps, read and checked but not yet changed
/// (H5mdTrajectoryWriter::prepare_resume).
struct H5mdResume {
    std::filesystem::path file;
    std::size_t frames = 0;  ///< the frames kept (those with step <= the resume step)
};

/// Writes `file`: /h5md (version 1.1, author, creator, the units module), /particles/grains
/// (box; id, species 1, radius: time-independent; position, velocity [T][N][2], omega,
/// angle [T][N]: time-dependent, velocity's, omega's and angle's step and time hard links
/// to position's) and /particles/walls (box; id, species 2, radius, position [Nw][2]: all
/// time-independent, written with the first frame). SI units, each `value` and `time`
/// dataset with a `unit` attribute. No object records a modification time, so the same
/// frames give the same file, byte for byte. The writer is move-only; its file stays open
/// until finish() or destruction.
class H5mdTrajectoryWriter {
  public:
    /// Creates `file` (truncating one left by an earlier run); the directory must exist.
    /// Throws EnvironmentError if it cannot be created.
    H5mdTrajectoryWriter(std::filesystem::path file, H5mdBox box, H5mdOptions options);

    /// Reads what a restart from the checkpoint at `up_to_step` keeps, changing nothing:
    /// the frames with step <= up_to_step. `last_frame_step`, when given, is the step of the
    /// last frame the file must hold (the last one due at or before up_to_step). Throws
    /// InputError naming the file if it is missing, not a readable HDF5 file, not a
    /// trajectory of this writer's layout, its elements disagree on the number of frames,
    /// its steps do not increase, or the frame of last_frame_step is missing.
    static H5mdResume prepare_resume(const std::filesystem::path& file, std::int64_t up_to_step,
                                     std::optional<std::int64_t> last_frame_step = {});

    /// Continues a prepared trajectory: drops the frames after the kept ones (the datasets'
    /// extent is set back) and appends from there. The deflate level of `options` is
    /// ignored (the datasets keep their own filters).
    static H5mdTrajectoryWriter resume(const H5mdResume& plan, H5mdOptions options);

    H5mdTrajectoryWriter(H5mdTrajectoryWriter&&) noexcept;
    H5mdTrajectoryWriter& operator=(H5mdTrajectoryWriter&&) noexcept;
    ~H5mdTrajectoryWriter();

    /// Appends one frame and flushes the file. `ids[i]` is the stable id of `particles[i]`
    /// (an empty span: 0..n-1 in table order). The moving particles must be the same (ids,
    /// radii) in every frame, and the fixed ones the same in place too; the first frame
    /// after a new start writes them (id, radius; the walls' positions). Throws
    /// std::invalid_argument if ids has another size, step < 0 or does not follow the
    /// previous frame's, or time_s is not finite; std::logic_error after finish() or if
    /// the particles changed; EnvironmentError if HDF5 fails to write.
    void write_frame(std::int64_t step, double time_s, const ParticleTable& particles,
                     std::span<const std::uint32_t> ids);

    /// Makes the frames written so far durable (HDF5 flush, then fsync): called before a
    /// checkpoint is written.
    void flush();

    /// Closes the file; later write_frame calls throw.
    void finish();

    /// The frames in the file (written or kept).
    std::size_t frames() const;

  private:
    struct File;
    explicit H5mdTrajectoryWriter(std::unique_ptr<File> file);
    std::unique_ptr<File> file_;
};

}  // namespace granpipe
