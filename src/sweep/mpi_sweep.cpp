// The MPI path of `viabot sweep` (see mpi_sweep.hpp for the protocol).
#include "viabot/sweep/mpi_sweep.hpp"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <deque>
#include <string>
#include <vector>

namespace viabot::sweep {
namespace {

constexpr int kTagWork = 1;
constexpr int kTagStop = 2;
constexpr int kTagResult = 3;

void check(int code, const char* what) {
  if (code != MPI_SUCCESS) throw Error(std::string("MPI: ") + what + " failed (error " + std::to_string(code) + ")");
}

RunRecord receive_result(const MPI_Status& probed) {
  int length = 0;
  check(MPI_Get_count(&probed, MPI_CHAR, &length), "MPI_Get_count");
  std::string line(static_cast<std::size_t>(length), '\0');
  check(MPI_Recv(line.data(), length, MPI_CHAR, probed.MPI_SOURCE, kTagResult, MPI_COMM_WORLD, MPI_STATUS_IGNORE),
        "MPI_Recv of a result");
  auto r = from_log_line(line);
  VIABOT_ASSERT(r.has_value(), "a worker's record arrives intact");
  return std::move(*r);
}

void worker_loop(const SweepSpec& spec, SweepResult& result) {
  for (;;) {
    std::int64_t index = 0;
    MPI_Status status;
    check(MPI_Recv(&index, 1, MPI_INT64_T, 0, MPI_ANY_TAG, MPI_COMM_WORLD, &status), "MPI_Recv of work");
    if (status.MPI_TAG == kTagStop) return;
    const std::string line = to_log_line(evaluate_run(spec, index));
    check(MPI_Send(line.data(), static_cast<int>(line.size()), MPI_CHAR, 0, kTagResult, MPI_COMM_WORLD),
          "MPI_Send of a result");
    ++result.runs_executed;
  }
}

}  // namespace

bool mpi_compiled() { return true; }

bool mpi_launched() {
  return std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr || std::getenv("PMIX_RANK") != nullptr ||
         std::getenv("PMI_RANK") != nullptr;
}

MpiSession::MpiSession(int* argc, char*** argv) {
  check(MPI_Init(argc, argv), "MPI_Init");
  initialized_ = true;
  check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

MpiSession::~MpiSession() {
  if (initialized_) MPI_Finalize();
}

SweepResult run_sweep_mpi(const MpiSession& session, const SweepSpec& spec, const std::filesystem::path& out,
                          const SweepOptions& options) {
  SweepResult result;
  if (session.rank() != 0) {
    int ok = 0;
    check(MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
    if (ok) worker_loop(spec, result);
    return result;
  }

  // Rank 0: open the folder, then tell the workers whether to wait for work.
  std::optional<SweepFolder> folder;
  std::vector<std::int64_t> pending;
  int ok = 0;
  try {
    options.validate();
    folder.emplace(SweepFolder::open(spec, out, options.shard, options.force));
    pending = folder->pending();
    if (options.max_new_runs >= 0 && static_cast<std::int64_t>(pending.size()) > options.max_new_runs) {
      pending.resize(static_cast<std::size_t>(options.max_new_runs));
    }
    ok = 1;
  } catch (...) {
    MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD);
    throw;
  }
  check(MPI_Bcast(&ok, 1, MPI_INT, 0, MPI_COMM_WORLD), "MPI_Bcast");
  result.runs_in_shard = folder->shard_size();
  result.runs_reused = folder->reused();

  std::size_t next = 0;
  std::size_t received = 0;
  const std::size_t total = pending.size();
  std::vector<int> outstanding(static_cast<std::size_t>(session.size()), 0);
  std::vector<bool> stopped(static_cast<std::size_t>(session.size()), false);
  auto give = [&](int worker) {
    if (next < total) {
      const std::int64_t index = pending[next++];
      check(MPI_Send(&index, 1, MPI_INT64_T, worker, kTagWork, MPI_COMM_WORLD), "MPI_Send of work");
      ++outstanding[static_cast<std::size_t>(worker)];
    } else if (outstanding[static_cast<std::size_t>(worker)] == 0 && !stopped[static_cast<std::size_t>(worker)]) {
      const std::int64_t none = -1;
      check(MPI_Send(&none, 1, MPI_INT64_T, worker, kTagStop, MPI_COMM_WORLD), "MPI_Send of stop");
      stopped[static_cast<std::size_t>(worker)] = true;
    }
  };
  auto accept = [&](RunRecord r) {
    folder->record(std::move(r));
    folder->sync_if_due();
    ++received;
    if (options.progress) options.progress(folder->done(), folder->shard_size());
  };
  for (int w = 1; w < session.size(); ++w) {
    for (int d = 0; d < kPipelineDepth; ++d) give(w);
    if (outstanding[static_cast<std::size_t>(w)] == 0) give(w);  // a stop: no work at all for it
  }
  try {
  while (received < total) {
    // Every result that has arrived, each answered by the next index.
    for (;;) {
      int flag = 0;
      MPI_Status status;
      check(MPI_Iprobe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &flag, &status), "MPI_Iprobe");
      if (!flag) break;
      accept(receive_result(status));
      --outstanding[static_cast<std::size_t>(status.MPI_SOURCE)];
      give(status.MPI_SOURCE);
    }
    if (next < total) {
      const std::int64_t index = pending[next++];
      accept(evaluate_run(spec, index));
      ++result.runs_executed;
    } else if (received < total) {
      MPI_Status status;
      check(MPI_Probe(MPI_ANY_SOURCE, kTagResult, MPI_COMM_WORLD, &status), "MPI_Probe");
    }
  }
  } catch (const std::exception& e) {
    // The workers are blocked on rank 0: a failure here (a full disk) ends the job.
    std::fprintf(stderr, "viabot: error: %s\n", e.what());
    MPI_Abort(MPI_COMM_WORLD, 1);
  }
  for (int w = 1; w < session.size(); ++w) give(w);
  result.runs_executed = static_cast<std::int64_t>(received);
  if (auto summary = folder->finish()) {
    result.complete = true;
    result.summary = std::move(*summary);
  }
  return result;
}

}  // namespace viabot::sweep
