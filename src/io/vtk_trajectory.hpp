// Trajectories for ParaView: one VTK XML PolyData file (.vtp) per frame with the moving
// grains, one with the fixed wall grains written once, and a ParaView collection (.pvd)
// listing every frame with its time. The arrays are binary (appended raw data,
// zlib-compressed: io/vtk_appended.hpp). Each file is written atomically (AtomicFile),
// and the .pvd is rewritten after every frame, so what is on disk is always a valid
// trajectory, also after a crash. See docs/trajectories.md for the arrays and their units.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "state/particle_table.hpp"

namespace granpipe {

/// Writes `<directory>/<basename>_<step, 10 digits>.vtp` per frame (the particles that
/// are not fixed), `<directory>/<basename>_walls.vtp` once (the fixed ones, which never
/// move) and `<directory>/<basename>.pvd`, which lists both at every time as the parts
/// "grains" and "walls". Points are the particle centres (m, z = 0); point data: id
/// (Int64), kind (Int32: 0 grain, 1 wall grain), radius (m), velocity (m/s, vz = 0), omega
/// (rad/s), angular_velocity (0, 0, omega) (rad/s), angle (rad). Each frame also carries
/// FieldData TimeValue (s) and step (ASCII).
class VtkTrajectoryWriter {
  public:
    /// One frame of the collection; `file` is relative to the directory.
    struct Frame {
        std::int64_t step = 0;
        double time_s = 0.0;
        std::string file;
        bool operator==(const Frame&) const = default;
    };

    /// Starts a new trajectory: creates `directory` if needed, removes frames of
    /// `basename` left by an earlier run (`<basename>_<digits>.vtp`, its walls file and
    /// `.part` leftovers) and writes an empty .pvd. `basename` must be non-empty and contain no
    /// '/' (std::invalid_argument otherwise).
    explicit VtkTrajectoryWriter(std::filesystem::path directory,
                                 std::string basename = "trajectory");

    /// Writes one frame and rewrites the .pvd. `ids[i]` is the stable id of
    /// `particles[i]`; an empty span means ids 0..n-1 in table order. The first frame
    /// this writer writes also writes the walls file from the fixed particles (after a
    /// resume: the same bytes again); later frames' fixed particles must be the same.
    /// Throws std::invalid_argument if ids has another size, step < 0, step is not
    /// greater than the previous frame's, or time_s is not finite; std::logic_error after
    /// finish() or if the fixed particles changed; std::system_error if a file cannot be
    /// written.
    void write_frame(std::int64_t step, double time_s, const ParticleTable& particles,
                     std::span<const std::uint32_t> ids);

    /// Ends the trajectory (the .pvd is already complete); later write_frame calls throw.
    void finish();

    /// Continues a trajectory after a restart from `up_to_step`: keeps the frames of
    /// `basename` with step <= up_to_step (times from the old .pvd, or from the frame's
    /// TimeValue if the .pvd missed it), deletes later .vtp files and `.part`
    /// leftovers, keeps the walls file, and rewrites the .pvd. A missing directory or .pvd
    /// is not an error
    /// (the kept frames are whatever .vtp files exist). Throws InputError naming the
    /// file if a kept frame has no readable time.
    static VtkTrajectoryWriter resume(std::filesystem::path directory, std::string basename,
                                      std::int64_t up_to_step);

    /// The frames written or kept so far, by ascending step.
    const std::vector<Frame>& frames() const { return frames_; }

    /// `<directory>/<basename>.pvd`.
    std::filesystem::path collection_path() const;

    /// `<basename>_<step zero-padded to 10 digits>.vtp`.
    static std::string frame_file_name(std::string_view basename, std::int64_t step);

    /// `<basename>_walls.vtp`: the fixed particles.
    static std::string static_file_name(std::string_view basename);

  private:
    VtkTrajectoryWriter(std::filesystem::path directory, std::string basename,
                        std::int64_t keep_up_to_step);
    void adopt_existing_frames(std::int64_t keep_up_to_step);
    void adopt_static_part(bool resuming);
    void write_static_part(const ParticleTable& fixed, std::span<const std::uint32_t> ids);
    void write_collection() const;

    std::filesystem::path directory_;
    std::string basename_;
    std::vector<Frame> frames_;
    bool has_static_part_ = false;                   // the walls file exists and the .pvd lists it
    std::optional<ParticleTable> static_particles_;  // as written by this writer
    bool finished_ = false;
};

}  // namespace granpipe
