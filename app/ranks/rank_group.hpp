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

// MPI_Barrier on MPI_COMM_WORLD (rank 0 made the output folder, the others wait for it).
void wait_for_every_rank();

}  // namespace hemosph::app
