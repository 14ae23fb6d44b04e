// SPDX-License-Identifier: MIT
// Checkpoints: everything a run needs to continue exactly where it was (DESIGN.md section 7).
// One HDF5 file holds every registered particle field flagged kCheckpoint (rows in the solver's
// current order, raw values), the solver's clock and counters, its cell grid (so the restarted
// run sums in the same order and continues bit for bit), the flow-rate controller's force scale,
// the run loop's output counters and each run observer's state under its name (/observers/NAME). Written atomically: a
// temporary file is written, flushed and fsync'ed, the previous checkpoint is kept as
// checkpoint.prev.h5 and the new one renamed over checkpoint.h5, so a kill at any moment leaves
// at least one complete checkpoint. Across ranks (issue 22) the ranks write the particle fields
// together (rows in id order, app/output/rows_across_ranks.hpp), then rank 0 alone adds the rest;
// the file is the checkpoint of one process holding every particle, so a run continues from it on
// any number of ranks.
#pragma once
#include <mpi.h>

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "app/scene.hpp"

namespace hemosph::app {

// The run loop's position in its output schedule, and the observers' states by name.
struct LoopState {
  std::int64_t k_out = 0, k_probe = 0;
  std::uint64_t next_extra = 0;
  double last_dt = 0.0, last_probe = -1.0, last_frame = -1.0;
  double output_interval = 0.0, probe_interval = 0.0;    // the schedule the counters count in
  std::map<std::string, std::vector<double>> observers;  // app/observers/observer.hpp
};

// DIR/checkpoint.h5 (the previous one kept as DIR/checkpoint.prev.h5). With a communicator every
// rank of it calls this with its own particles (the loop state and texts are rank 0's).
template <int D>
void write_checkpoint(const std::string& dir, const Scene<D>& scene, const LoopState& loop,
                      MPI_Comm ranks = MPI_COMM_NULL);

// Restores the particle fields, the solver's clock and the force scale into a scene built from
// the same case, and returns the loop state and the solver grid through the arguments. Throws
// CheckpointError (exit 4) naming the file and what does not match (not a checkpoint, truncated, another
// case, another particle count, other physics: the keys that differ).
template <int D>
LoopState read_checkpoint(const std::string& file, Scene<D>& scene, typename fluid::Solver<D>::Grid& grid);

}  // namespace hemosph::app
