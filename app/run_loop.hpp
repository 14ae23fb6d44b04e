// SPDX-License-Identifier: MIT
// `hemosph run` of a flow case: drives a scene to its end time, landing exactly on output, probe
// and validation times, with the scene's observers acting after each step (app/observers/); shows
// progress on stderr; writes snapshots, probes and summary.json; stops cleanly with a
// located message when the run blows up (frames and probes already written stay readable). Writes
// checkpoints (output/checkpoint.hpp) on a step or wall-time schedule, at the end and when
// interrupted, and continues from one (RunOptions::restart) appending to the same files.
#pragma once
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "app/errors.hpp"
#include "app/scene.hpp"
#include "app/validation/metric.hpp"

namespace hemosph::app {

struct RunOptions {
  std::string out_dir;
  std::string case_file;
  bool progress = true;         // progress lines on the log stream
  std::ostream* log = nullptr;  // default std::cerr
  std::string restart;          // a checkpoint to continue from (its run's own output folder)
  bool handle_signals = false;  // SIGINT/SIGTERM: finish the step, checkpoint, stop (the CLI sets it)
  // Several ranks (mpirun, app/ranks/rank_group.hpp): this process's rank of how many. Rank 0 writes
  // every output, from a view of the whole state gathered at probe and frame times.
  int rank = 0, ranks = 1;
};

struct RunOutcome {
  bool completed = false;
  bool interrupted = false;  // stopped by SIGINT/SIGTERM, checkpoint written
  // The class of the error that stopped the run (or failed its summary): stopped (blow-up),
  // output_failed, bad_input, internal; success when none did.
  ExitStatus failure = ExitStatus::success;
  std::string error;  // why the run stopped early
  std::uint64_t steps = 0;
  double simulated_time = 0.0;
  double wall_seconds = 0.0;
  double particle_steps_per_second = 0.0;
  std::vector<MetricRow> metrics;
  bool validation_passed() const;
  // The command's exit status for this outcome (app/errors.hpp).
  ExitStatus exit_status() const;
};

// Across ranks, every rank passes its scene (built whole: the run keeps its slab) and rank 0 also
// `view`, a second build of the case that the writers and the monitor read.
template <int D>
RunOutcome run_scene(Scene<D>& scene, const RunOptions& options, std::unique_ptr<Scene<D>> view = nullptr);

// The time-step factors of the model above their measured stable values (docs/stability.md), one
// sentence each naming the key, viscous first; empty when none is. `hemosph check` warns with
// them, and the growth check gives the first as the cause of an instability.
template <int D>
std::vector<std::string> factors_above_stable(const fluid::Model<D>& m);

}  // namespace hemosph::app
