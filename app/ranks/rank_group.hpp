// SPDX-License-Identifier: MIT
// The processes of one run started by mpirun (issue 22): MPI is started only when a launcher
// started this process (a plain `hemosph run` never touches MPI), and every collective decision of
// the run loop goes through here: an error on one rank (a blow-up check, a file that cannot be
// written) ends every rank with that rank's error, its class (and so its exit status) kept.
#pragma once
#include <functional>

namespace hemosph::app {

class MpiSession {
 public:
  MpiSession();  // MPI_Init where a launcher started this process
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;
  bool active() const { return active_; }
  int rank() const { return rank_; }
  int size() const { return size_; }

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

// Whether a launcher (mpirun, srun with PMI) started this process.
bool launched_by_mpi_launcher();

// Runs f on every rank of MPI_COMM_WORLD; where it threw on some rank, every rank throws the
// exception of the lowest such rank (fluid::SimulationError with its time, step and particle,
// InputError, OutputError, CheckpointError, or std::runtime_error for anything else).
void on_every_rank(const std::function<void()>& f);

// f, through on_every_rank where the run is across ranks.
inline void on_every_rank_if(bool across_ranks, const std::function<void()>& f) {
  if (across_ranks)
    on_every_rank(f);
  else
    f();
}

// Whether the error being handled was one on_every_rank made every rank's (then every rank ends
// alike and rank 0 says it); any other error on one rank ends the run with `abort_every_rank`.
bool error_shared_by_every_rank();

// MPI_Abort: the error of this rank alone ends every rank (the others may wait in an exchange).
[[noreturn]] void abort_every_rank(int status);

}  // namespace hemosph::app
