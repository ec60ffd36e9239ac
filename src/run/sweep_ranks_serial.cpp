// A build without MPI (GRANPIPE_WITH_MPI=OFF): one process, rank 0 of 1. Under mpirun
// with several ranks each process would run every member into the same directory, so it
// refuses.
#include <fmt/format.h>

#include <cstdlib>
#include <string>

#include "core/error.hpp"
#include "run/sweep_ranks.hpp"

namespace granpipe {

SweepRanks::SweepRanks() {
    const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
    if (size != nullptr && std::string(size) != "1")
        throw EnvironmentError(fmt::format(
            "this granpipe was built without MPI (GRANPIPE_WITH_MPI=OFF) and runs under mpirun "
            "with {} ranks: run the sweep in one process (--jobs), or build with MPI",
            size));
}
SweepRanks::~SweepRanks() = default;

int SweepRanks::from_rank0(int value) const {
    return value;
}
int SweepRanks::largest(int value) const {
    return value;
}
bool SweepRanks::built_with_mpi() {
    return false;
}

}  // namespace granpipe
