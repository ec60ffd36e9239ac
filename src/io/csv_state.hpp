// A ParticleTable as CSV: the format of initial states, final.csv and snapshots.
// Header `x,y,radius,vx,vy,omega,fixed` (SI: m, m/s, rad/s; fixed 0/1, 1 for wall
// grains), optionally a trailing `angle` column (rad). Readers also accept an optional
// `density` column (kg/m^3); writers do not write ParticleRecord::density. See
// docs/config.md.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string_view>

#include "io/particle_table.hpp"

namespace granpipe {

/// Writes `table` as CSV, atomically (AtomicFile). Doubles in shortest round-trip
/// form, so read_state_csv gives back the same bits.
void write_state_csv(const std::filesystem::path& path, const ParticleTable& table,
                     bool with_angle = false);

/// The same CSV text to a stream.
void write_state_csv(std::ostream& out, const ParticleTable& table, bool with_angle = false);

/// Reads a state CSV. Columns in any order; x, y, radius required; vx, vy, omega,
/// fixed, angle and density (kg/m^3, 0: the scenario's) default to 0; lines starting with '#' and
/// blank lines are skipped. Throws InputError "<file>:<line>: ..." for a missing file, a missing or
/// unknown column, a non-number, radius <= 0, fixed not 0/1, or no particles.
ParticleTable read_state_csv(const std::filesystem::path& path);

/// As read_state_csv, from a stream; `source_name` names it in messages.
ParticleTable parse_state_csv(std::istream& in, std::string_view source_name);

}  // namespace granpipe
