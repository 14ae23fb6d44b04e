// SPDX-License-Identifier: MIT
// What watches a run: the probes and writers, the validation monitor, the blow-up checks and the
// flow-rate controller, all with one small interface. The run loop (app/run_loop.cpp) is the
// schedule: after every step it calls on_step, at probe times on_sample, at frame times on_frame;
// the checkpoint stores each observer's state under its name, and summary.json gets each one's part.
// The scene's observers are registered by make_observers (registry.cpp).
#pragma once
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "app/scene.hpp"

namespace hemosph::app {

// The step just taken, for the observers that report it.
struct StepInfo {
  double dt = 0.0;
  std::string limit = "-";  // the limit that set it, or "output time"
};

// Where a restarted run continues its files: the times of the last probe row and the last frame
// on the stopped run's schedule (rows and frames after them are dropped).
struct Resume {
  std::optional<double> last_probe, last_frame;
};

template <int D>
class Observer {
 public:
  virtual ~Observer() = default;
  // Its name: the group of its state in the checkpoint and its key in summary.json.
  virtual std::string name() const = 0;
  // After every step (checks throw fluid::SimulationError; a controller adjusts the forcing).
  virtual void on_step(Scene<D>&, const StepInfo&) {}
  // At every probe time, and at the extra times it asks for.
  virtual void on_sample(Scene<D>&, const StepInfo&) {}
  virtual std::vector<double> sample_times() const { return {}; }
  // At every output (frame) time.
  virtual void on_frame(Scene<D>&) {}
  // Its running state, written into checkpoints and restored on --restart (empty: none).
  virtual std::vector<double> state() const { return {}; }
  virtual void restore(const std::vector<double>&) {}
  // Its part of summary.json (under name()) and of the closing paragraph; a note of its files.
  virtual std::optional<nlohmann::json> summary() const { return std::nullopt; }
  virtual void report(std::ostream&) const {}
  virtual std::string files() const { return ""; }
};

template <int D>
using Observers = std::vector<std::unique_ptr<Observer<D>>>;

// Which of them, across ranks (issue 22): `checks` (the blow-up checks, the controller) act on a
// rank's own particles on every rank, with reductions where they need the whole flow; `collective`
// (snapshots, probes.csv, vessel.csv, drug_crossing.csv) run on every rank on its own particles
// and reduce or write together, rank 0 writing the rows; `bodies` (the cells' files) read the
// bodies only, which every rank holds whole (replicated): rank 0 writes them from its own scene;
// `view` (the validation monitor) reads the whole state, rank 0's gathered view of it. On one
// process: `all`.
enum class ObserverRole { all, checks, collective, bodies, view };

// The observers of one role a scene's run needs, in the order they act: checks and controller
// first (on_step), then the writers and the monitor (on_sample, on_frame).
template <int D>
Observers<D> make_observers(Scene<D>& scene, const std::string& out_dir, const Resume& resume,
                            ObserverRole role = ObserverRole::all);

}  // namespace hemosph::app
