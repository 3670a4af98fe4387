// The build without MPI: one rank, the local runner.
#include "viabot/sweep/mpi_sweep.hpp"

namespace viabot::sweep {

bool mpi_compiled() { return false; }
bool mpi_launched() { return false; }

MpiSession::MpiSession(int*, char***) {}
MpiSession::~MpiSession() = default;

SweepResult run_sweep_mpi(const MpiSession&, const SweepSpec& spec, const std::filesystem::path& out,
                          const SweepOptions& options) {
  SweepOptions one = options;
  one.threads = 1;
  return run_sweep(spec, out, one);
}

}  // namespace viabot::sweep
