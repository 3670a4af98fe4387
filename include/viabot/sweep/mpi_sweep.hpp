#pragma once
// A sweep over MPI ranks (OpenMPI; compiled only when CMake finds MPI).
//
// Protocol (MPI_COMM_WORLD, rank 0 the coordinator):
//   - every rank loads the same sweep; rank 0 alone opens the folder and
//     broadcasts whether it could;
//   - rank 0 sends each worker up to kPipelineDepth run indices, and one more
//     each time a result (the record's log line) comes back, so that workers
//     never wait for rank 0; between messages rank 0 runs indices itself;
//   - when every index is done rank 0 sends each worker a stop message and
//     writes the folder.
// Load balancing is dynamic (whoever is free takes the next index) and every
// record is a pure function of its index, so the output equals the
// single-process output byte for byte (sweep_runner.hpp). Each rank runs one
// run at a time: start one rank per core.
#include <filesystem>

#include "viabot/sweep/sweep_runner.hpp"

namespace viabot::sweep {

inline constexpr int kPipelineDepth = 2;

/// True if this build has the MPI path.
bool mpi_compiled();

/// True if this process was started by mpirun/srun (OMPI_COMM_WORLD_SIZE,
/// PMIX_RANK or PMI_RANK in the environment), so that MPI should be used.
bool mpi_launched();

/// MPI_Init / MPI_Finalize for the duration of a command.
class MpiSession {
 public:
  MpiSession(int* argc, char*** argv);  ///< without MPI compiled: a 1-rank session
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialized_ = false;
};

/// The sweep over every rank of the session. On rank 0 returns what
/// run_sweep() returns (options.threads is ignored: one run per rank at a
/// time); on the other ranks a result with only runs_executed set.
SweepResult run_sweep_mpi(const MpiSession& session, const SweepSpec& spec, const std::filesystem::path& out,
                          const SweepOptions& options);

}  // namespace viabot::sweep
