// A particle table as a reader gives it (io/csv_state.hpp, io/lammps_data.hpp,
// io/lammps_dump.hpp): the particles (state/particle_table.hpp) with what the checks of an
// initial state need to name a row, and the most rows a reader may read.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "state/particle_table.hpp"

namespace granpipe {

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
/// state/memory_budget.hpp); the particle past it is an InputError naming its line,
/// `max_rows` and `reason`.
struct RowLimit {
    std::size_t max_rows = static_cast<std::size_t>(-1);
    std::string reason;
};

}  // namespace granpipe
