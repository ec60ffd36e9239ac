// A ParticleTable as CSV: the format of initial states, final.csv and snapshots.
// Header `x,y,radius,vx,vy,omega,fixed` (SI: m, m/s, rad/s; fixed 0/1, 1 for wall
// grains), optionally a trailing `angle` column (rad). Readers also accept optional
// `density` (kg/m^3) and `id` columns; writers write neither. Columns are matched by
// name (io/column_map.hpp). See docs/config.md, "Initial-state files".
#pragma once

#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <string_view>

#include "io/particle_file.hpp"

namespace granpipe {

/// Writes `table` as CSV, atomically (AtomicFile). Doubles in shortest round-trip
/// form, so read_state_csv gives back the same bits.
void write_state_csv(const std::filesystem::path& path, const ParticleTable& table,
                     bool with_angle = false);

/// The same CSV text to a stream.
void write_state_csv(std::ostream& out, const ParticleTable& table, bool with_angle = false);

/// Reads a state CSV. Columns in any order; x, y, radius required; vx, vy, omega,
/// fixed, angle and density (kg/m^3, 0: the scenario's) default to 0; `id` (an integer
/// >= 0, each once) is kept in ParticleFile::ids; a pandas index column is ignored, and
/// other unknown columns are ignored with one warning (ParticleFile::warnings). Lines
/// starting with '#' and blank lines are skipped. Throws InputError "<file>:<line>: ..."
/// for a missing file, a missing or repeated column, a non-number or non-finite number,
/// radius <= 0, density < 0, fixed not 0/1, a repeated id, or no particles.
ParticleFile read_state_file(const std::filesystem::path& path, const RowLimit& limit = {});

/// As read_state_file, from a stream; `source_name` names it in messages.
ParticleFile parse_state_file(std::istream& in, std::string_view source_name,
                              const RowLimit& limit = {});

/// read_state_file's particles only (final.csv, snapshots).
ParticleTable read_state_csv(const std::filesystem::path& path);

/// As read_state_csv, from a stream.
ParticleTable parse_state_csv(std::istream& in, std::string_view source_name);

}  // namespace granpipe
