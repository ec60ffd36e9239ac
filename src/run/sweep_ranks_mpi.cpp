// A build with MPI (GRANPIPE_WITH_MPI=ON). Only the main thread calls MPI (the
// members' threads do not), so MPI_THREAD_FUNNELED is enough.
#include <mpi.h>

#include <cstdlib>
#include <exception>

#include "core/error.hpp"
#include "run/sweep_ranks.hpp"

namespace granpipe {

namespace {

/// Whether mpirun (OpenMPI's, or any PMIx launcher) started this process.
bool launched_by_mpirun() {
    return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr;
}

void check(int status, const char* what) {
    if (status != MPI_SUCCESS) throw EnvironmentError(std::string("MPI: ") + what + " failed");
}

}  // namespace

SweepRanks::SweepRanks() {
    if (!launched_by_mpirun()) return;
    int provided = 0;
    check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
    initialised_ = true;
    check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
    check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

SweepRanks::~SweepRanks() {
    if (initialised_ && std::uncaught_exceptions() == 0) MPI_Finalize();
}

int SweepRanks::from_rank0(int value) const {
    if (!initialised_) return value;
    check(MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
    return value;
}

int SweepRanks::largest(int value) const {
    if (!initialised_) return value;
    int out = value;
    check(MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD), "MPI_Allreduce");
    return out;
}

bool SweepRanks::built_with_mpi() {
    return true;
}

}  // namespace granpipe
