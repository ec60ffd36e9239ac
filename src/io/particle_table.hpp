// A plain table of particles, the exchange format between the engine and files:
// initial states read from CSV, LAMMPS data or dump files, final.csv, snapshots.
// Units: SI (m, m/s, rad, rad/s). Wall grains have fixed = true.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace granpipe {

struct ParticleRecord {
    double x = 0.0;        ///< m, along the pipe axis
    double y = 0.0;        ///< m, across the pipe
    double radius = 0.0;   ///< m
    double vx = 0.0;       ///< m/s
    double vy = 0.0;       ///< m/s
    double omega = 0.0;    ///< rad/s, counter-clockwise positive
    double angle = 0.0;    ///< rad, rotation angle since the start (for drawing)
    bool fixed = false;    ///< true for wall grains
    double density = 0.0;  ///< kg/m^3; 0: the scenario's grains.density_kg_m3

    bool operator==(const ParticleRecord&) const = default;
};

using ParticleTable = std::vector<ParticleRecord>;

/// A particle table as read from a file, with what the checks of an initial state need
/// to name a row: where each particle came from, the file's own ids, its box.
struct ParticleFile {
    std::string source;                 ///< the file's name, as given
    ParticleTable particles;            ///< in file order (LAMMPS data: by id)
    std::vector<std::size_t> lines;     ///< the line of each particle's row, 1-based
    std::vector<std::int64_t> ids;      ///< the file's ids, parallel to particles; empty if none
    std::vector<std::string> warnings;  ///< one line each, e.g. columns that were ignored
    /// The periodic box of a LAMMPS file (m): x_lo, x_hi, y_lo, y_hi; none for a CSV.
    std::optional<std::array<double, 4>> box;

    /// "state.csv:7" for particle k.
    std::string where(std::size_t k) const { return source + ":" + std::to_string(lines[k]); }
};

/// How many particles a reader may read at most (the memory of the machine: see
/// engine/memory_budget.hpp); the particle past it is an InputError naming its line,
/// `max_rows` and `reason`.
struct RowLimit {
    std::size_t max_rows = static_cast<std::size_t>(-1);
    std::string reason;
};

}  // namespace granpipe
