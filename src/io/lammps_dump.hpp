// Trajectories for OVITO: LAMMPS text dumps (`dump custom` layout) with the columns
// `id type radius x y z vx vy vz omegaz angle`, one frame per output step, streamed to
// `<file>.part` (AtomicFile) and renamed onto `<file>` by finish(); also the reader that
// imports them back. Conventions (docs/trajectories.md): SI units, 2D in the x-y plane
// (z = vz = 0), omegaz = omega, type 1 grain, type 2 wall grain, LAMMPS id = granpipe id
// + 1 (LAMMPS ids start at 1), box bounds `pp ff pp` (periodic pipe axis, walls across).
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/atomic_file.hpp"
#include "io/particle_file.hpp"

namespace granpipe {

/// Atom types in a dump.
inline constexpr int kDumpGrainType = 1;
inline constexpr int kDumpWallType = 2;

/// One frame read back from a dump; `id`, `type` and `particles` run parallel, in file
/// order. particles[i].fixed is type == kDumpWallType; density is 0 (not in the dump).
struct LammpsDumpFrame {
    std::int64_t step = 0;
    double box[4] = {0.0, 0.0, 0.0, 0.0};  ///< xlo, xhi, ylo, yhi (m)
    std::vector<std::int64_t> id;          ///< LAMMPS atom ids as in the file
    std::vector<int> type;
    ParticleTable particles;
    std::vector<std::size_t> line;      ///< the line of each atom's row
    std::vector<std::string> warnings;  ///< e.g. the columns the reader ignored
};

/// Streams frames to `<file>.part`, flushed after each frame, so a crash leaves every
/// complete frame on disk; finish() renames it onto `<file>`. Destroying the writer
/// without finish() removes the `.part` (as AtomicFile does), so call finish() also
/// when a run ends with an error.
class LammpsDumpWriter {
  public:
    /// Starts an empty dump (truncates `<file>.part`; the directory must exist).
    explicit LammpsDumpWriter(std::filesystem::path file);

    /// Appends one frame. `ids[i]` is the granpipe id of `particles[i]` (written as
    /// ids[i] + 1); an empty span means ids 0..n-1 in table order. Box bounds in m;
    /// x is periodic, y is widened where needed so that every particle lies inside with
    /// its radius (enclose_particles), as LAMMPS' read_dump requires of fixed bounds.
    /// Throws std::invalid_argument if ids has another size or step does not exceed the
    /// previous frame's; std::logic_error after finish(); std::system_error on a write
    /// failure.
    void write_frame(std::int64_t step, const ParticleTable& particles,
                     std::span<const std::uint32_t> ids, double box_xlo, double box_xhi,
                     double box_ylo, double box_yhi);

    /// Flushes, fsyncs and renames the dump onto its name. Call once.
    void finish();

    /// Continues a dump after a restart from `up_to_step`: keeps the frames with step <=
    /// up_to_step of the newest copy on disk (a crashed `<file>.part`, else the finished
    /// `<file>`), drops the rest, including a frame cut off by a crash, and appends after
    /// them. No dump on disk: starts empty. Throws InputError "<file>:<line>: ..." if a
    /// complete frame is malformed.
    static LammpsDumpWriter resume(const std::filesystem::path& file, std::int64_t up_to_step);

    /// The step of the last frame written or kept, if any.
    std::optional<std::int64_t> last_step() const { return last_step_; }

  private:
    AtomicFile out_;
    std::optional<std::int64_t> last_step_;
    bool finished_ = false;
};

/// Reads every frame of a dump. Columns are found by name in the `ITEM: ATOMS` line
/// (io/column_map.hpp): id, type, x, y required; radius, vx, vy, omegaz, angle optional
/// (0 when absent); z and vz skipped; others ignored, named in the frame's warnings.
/// Throws InputError "<file>:<line>: ..." for a missing file, a malformed or truncated
/// frame, a non-number or non-finite number, ids or types below 1, box bounds lo >= hi.
std::vector<LammpsDumpFrame> read_lammps_dump(const std::filesystem::path& path);

/// As read_lammps_dump, from a stream; `source_name` names it in messages.
std::vector<LammpsDumpFrame> parse_lammps_dump(std::istream& in, std::string_view source_name);

/// The last frame of a dump as an initial state: particles, ids, lines, box, warnings.
/// As read_lammps_dump, and: `radius` is required (> 0), ids are unique, at most
/// `limit.max_rows` atoms.
ParticleFile read_lammps_dump_state(const std::filesystem::path& path, const RowLimit& limit = {});

/// As read_lammps_dump_state, from a stream.
ParticleFile parse_lammps_dump_state(std::istream& in, std::string_view source_name,
                                     const RowLimit& limit = {});

}  // namespace granpipe
