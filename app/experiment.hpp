// SPDX-License-Identifier: MIT
// What a case file asks hemosph to do, as one interface that `hemosph run`, `check` and `validate`
// use without knowing the kind: a flow scene (fluid, walls, bodies, app/scene.hpp), the
// optical-tweezers stretch of one cell (a `stretch` section, app/cells/stretch_experiment.hpp) or
// drug particles walking through a porous matrix (a `drug_particles` section,
// app/porous/drug_walk.hpp). The registry picks the kind from the section a case has, and refuses a
// validation type that another kind runs before anything is computed.
#pragma once
#include <memory>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "app/case/reader.hpp"
#include "app/run_loop.hpp"

namespace hemosph::app {

// What `hemosph check` is asked beyond the case: the rank counts to plan a domain decomposition for.
struct CheckOptions {
  std::vector<int> ranks;
};

class Experiment {
 public:
  virtual ~Experiment() = default;
  // The case's name (its `name` key, or the file's stem): the default output folder runs/NAME.
  const std::string& name() const { return name_; }
  // `hemosph check`: validates the case and prints what running it will cost; returns the number
  // of warnings. It may advance the experiment (calibration steps): run a fresh one afterwards.
  virtual int check(std::ostream& out, const CheckOptions& options) = 0;
  // Runs to the end, writing the outputs and summary.json into options.out_dir.
  virtual RunOutcome run(const RunOptions& options) = 0;

 protected:
  explicit Experiment(std::string name) : name_(std::move(name)) {}

 private:
  std::string name_;
};

struct ExperimentKind {
  std::string_view name;     // "flow", "stretch", "drug_walk"
  std::string_view section;  // the case section that selects it; empty for the default (flow)
  std::string_view what;
  std::unique_ptr<Experiment> (*make)(const CaseReader&);
};

// The kinds, the default last.
const std::vector<ExperimentKind>& experiment_kinds();
// The experiment of a case (the reader must outlive it). Throws CaseError for a bad case.
std::unique_ptr<Experiment> make_experiment(const CaseReader& reader);

}  // namespace hemosph::app
