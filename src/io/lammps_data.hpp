// LAMMPS data files for `atom_style sphere` (as `write_data` writes them), read as
// initial states and written so that users can hand our states to LAMMPS.
// Conventions (docs/config.md): 2D in the x-y plane (z = 0), omega = wz, radius =
// diameter / 2, density per atom in kg/m^3 with m = 4/3 pi r^3 rho (LAMMPS' read_data
// convention for spheres), wall grains identified by atom type (default type 2).
#pragma once

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <set>
#include <string_view>
#include <vector>

#include "io/particle_file.hpp"

namespace granpipe {

/// The simulation box of a data file (m).
struct LammpsBox {
    double xlo = 0.0, xhi = 1.0;
    double ylo = 0.0, yhi = 1.0;
    double zlo = -0.5, zhi = 0.5;  ///< a thin slab around z = 0 for 2D
    bool operator==(const LammpsBox&) const = default;
};

/// A data file's atoms, ordered by id; the vectors run parallel to `particles`.
struct LammpsData {
    LammpsBox box;
    ParticleTable particles;        ///< fixed: type in the wall set; density: per atom
    std::vector<std::int64_t> ids;  ///< LAMMPS atom ids, ascending
    std::vector<int> types;         ///< LAMMPS atom types
    bool operator==(const LammpsData&) const = default;
};

/// Atom types that mark wall grains unless the caller says otherwise.
inline const std::set<int> kDefaultLammpsWallTypes{2};

/// Reads a data file: header counts, box lines (`xlo xhi`, `ylo yhi`, `zlo zhi`; a
/// non-zero `xy xz yz` tilt is refused), `Atoms # sphere` with columns `id type
/// diameter density x y z [ix iy iz]`, optional `Velocities` (`id vx vy vz wx wy wz`;
/// missing: zero). Image flags are unwrapped: x + ix (xhi - xlo), y + iy (yhi - ylo).
/// Atoms whose type is in `wall_types` become fixed wall grains. `Masses` and other
/// sections are skipped. Every number must be finite; ids and types >= 1; box bounds lo
/// < hi. Throws InputError "<file>:<line>: ...".
LammpsData read_lammps_data(const std::filesystem::path& path,
                            const std::set<int>& wall_types = kDefaultLammpsWallTypes);

/// As read_lammps_data, from a stream; `source_name` names it in messages.
LammpsData parse_lammps_data(std::istream& in, std::string_view source_name,
                             const std::set<int>& wall_types = kDefaultLammpsWallTypes);

/// An initial state from a data file: the particles, ids and lines of the atoms (by id)
/// and the box. Reads as read_lammps_data, and refuses more than `limit.max_rows` atoms
/// (the header's count is checked before any atom is read).
ParticleFile read_lammps_state(const std::filesystem::path& path, const RowLimit& limit = {},
                               const std::set<int>& wall_types = kDefaultLammpsWallTypes);

/// As read_lammps_state, from a stream.
ParticleFile parse_lammps_state(std::istream& in, std::string_view source_name,
                                const RowLimit& limit = {},
                                const std::set<int>& wall_types = kDefaultLammpsWallTypes);

/// Writes `data` in the same format (Atoms # sphere with zero image flags, then
/// Velocities), doubles in shortest round-trip form, atomically (AtomicFile). Every
/// particle's density must be > 0 (make_lammps_data fills in a default).
/// Positions are written as they are; LAMMPS wraps them into a periodic box.
void write_lammps_data(const std::filesystem::path& path, const LammpsData& data);

/// The same text to a stream.
void write_lammps_data(std::ostream& out, const LammpsData& data);

/// `box` grown in y and z, where needed, until every particle lies inside it with its
/// radius: ylo <= y - r, y + r <= yhi, zlo <= -r, r <= zhi (z = 0), and each centre
/// strictly inside. LAMMPS drops the atoms outside a fixed (non-periodic) boundary, so
/// a box through the wall grains' centres loses half of them. x is the periodic axis and
/// is left as it is.
LammpsBox enclose_particles(LammpsBox box, const ParticleTable& particles);

/// Wraps a ParticleTable for writing: ids 1..n in table order, type `grain_type` for
/// mobile grains and `wall_type` for fixed ones; particles with density 0 get
/// `default_density_kg_m3` (the scenario's grains.density_kg_m3). The box is `box`
/// grown by enclose_particles().
LammpsData make_lammps_data(const ParticleTable& particles, const LammpsBox& box,
                            double default_density_kg_m3, int grain_type = 1, int wall_type = 2);

}  // namespace granpipe
