#include "io/initial_state.hpp"

#include <fmt/format.h>

#include <string>

#include "io/csv_state.hpp"
#include "io/lammps_data.hpp"
#include "io/lammps_dump.hpp"

namespace granpipe {

ParticleFile read_initial_state(const std::filesystem::path& path, const AvailableMemory& memory) {
    RowLimit limit;
    limit.max_rows = static_cast<std::size_t>(most_state_rows(memory));
    limit.reason = fmt::format(
        "a run of that many grains needs more than the {} bytes ({}) this machine has "
        "available ({}), at about {} bytes per grain",
        memory.bytes, human_bytes(memory.bytes), memory.source, kBytesPerGrain + kBytesPerStateRow);
    const std::string ext = path.extension().string();
    if (ext == ".csv") return read_state_file(path, limit);
    if (ext == ".dump" || ext == ".lammpstrj") return read_lammps_dump_state(path, limit);
    return read_lammps_state(path, limit);
}

}  // namespace granpipe
