// The processes of a sweep launched under mpirun (docs/sweeps.md, "On many
// machines"): the one place granpipe uses MPI. Built with MPI
// (GRANPIPE_WITH_MPI, sweep_ranks_mpi.cpp) and started by mpirun (OpenMPI's
// OMPI_COMM_WORLD_SIZE or PMIx's PMIX_RANK in the environment), the process is
// one rank of MPI_COMM_WORLD; otherwise (no mpirun, or a build without MPI:
// sweep_ranks_serial.cpp) it is rank 0 of 1 and MPI is never initialised.
// Members are spread over the ranks by index (run/sweep.hpp), so the results do
// not depend on the number of ranks.
#pragma once

namespace granpipe {

class SweepRanks {
  public:
    /// Initialises MPI when launched by mpirun in a build with MPI.
    SweepRanks();
    /// Finalises MPI, unless an exception is leaving the scope (then the process
    /// exits with its error's status and mpirun ends the other ranks).
    ~SweepRanks();
    SweepRanks(const SweepRanks&) = delete;
    SweepRanks& operator=(const SweepRanks&) = delete;

    int rank() const { return rank_; }
    int size() const { return size_; }
    /// Rank 0's `value`, on every rank (one rank decides, e.g. whether the
    /// directory is this sweep's).
    int from_rank0(int value) const;
    /// The largest `value` over the ranks; a barrier too.
    int largest(int value) const;
    /// Whether this build has MPI.
    static bool built_with_mpi();

  private:
    int rank_ = 0;
    int size_ = 1;
    bool initialised_ = false;
};

}  // namespace granpipe
