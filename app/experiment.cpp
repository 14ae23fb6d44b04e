// SPDX-License-Identifier: MIT
#include "app/experiment.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <iostream>
#include <variant>

#include "app/cells/stretch_experiment.hpp"
#include "app/check.hpp"
#include "app/errors.hpp"
#include "app/porous/drug_walk.hpp"
#include "app/scene.hpp"
#include "app/validation/validation_types.hpp"

namespace hemosph::app {
namespace {

// A fluid scene of 2 or 3 dimensions, built (and so checked) when the experiment is made.
class FlowExperiment final : public Experiment {
 public:
  explicit FlowExperiment(const CaseReader& r) : Experiment(r.case_name()), reader_(r) {
    with_dimension(r.dimension(), [&]<int D>() { scene_ = build_scene<D>(r); });
  }
  int check(std::ostream& out, const CheckOptions& options) override {
    return std::visit([&](auto& s) { return check_scene(reader_, *s, out, options.ranks); }, scene_);
  }
  RunOutcome run(const RunOptions& options) override {
    return std::visit(
        [&]<int D>(std::unique_ptr<Scene<D>>& s) {
          // Across ranks, where an observer reads the whole state (the validation monitor), rank 0
          // holds a second build of the case for it (the gathered view).
          auto view = options.ranks > 1 && options.rank == 0 && s->monitor ? build_scene<D>(reader_) : nullptr;
          return run_scene(*s, options, std::move(view));
        },
        scene_);
  }

 private:
  const CaseReader& reader_;
  std::variant<std::unique_ptr<Scene<2>>, std::unique_ptr<Scene<3>>> scene_;
};

// The experiments without a fluid scene: their drivers read the case when they run.
template <RunOutcome (*Run)(const CaseReader&, const std::string&, std::ostream&),
          int (*Check)(const CaseReader&, std::ostream&)>
class DriverExperiment final : public Experiment {
 public:
  explicit DriverExperiment(const CaseReader& r) : Experiment(r.case_name()), reader_(r) {}
  int check(std::ostream& out, const CheckOptions& options) override {
    if (!options.ranks.empty()) out << "--ranks: " << name() << " has no fluid particles to decompose\n";
    return Check(reader_, out);
  }
  RunOutcome run(const RunOptions& options) override {
    if (options.ranks > 1) throw InputError(name() + " has no fluid particles to split across ranks: run it on one");
    if (!options.restart.empty())
      throw InputError("--restart: only flow cases write checkpoints; run " + name() + " again instead");
    std::ostream& log = options.log ? *options.log : std::cerr;
    RunOutcome o = Run(reader_, options.out_dir, log);
    if (!o.completed) log << "error: " << o.error << "\n";
    return o;
  }

 private:
  const CaseReader& reader_;
};

template <class E>
std::unique_ptr<Experiment> make(const CaseReader& r) {
  return std::make_unique<E>(r);
}

}  // namespace

const std::vector<ExperimentKind>& experiment_kinds() {
  static const std::vector<ExperimentKind> kinds = {
      {"stretch", "stretch", "optical-tweezers stretching of one red cell, no fluid",
       make<DriverExperiment<run_stretch_experiment, check_stretch_experiment>>},
      {"drug_walk", "drug_particles", "drug particles walking through a porous matrix (or riding a frozen flow)",
       make<DriverExperiment<run_drug_walk, check_drug_walk>>},
      {"flow", "", "a fluid scene: SPH fluid, walls, obstacles, cells", make<FlowExperiment>},
  };
  return kinds;
}

std::unique_ptr<Experiment> make_experiment(const CaseReader& r) {
  for (const auto& kind : experiment_kinds()) {
    if (!kind.section.empty() && !r.has(std::string(kind.section))) continue;
    if (r.has("validation")) {
      const std::string type = r.choice("validation.type");
      const auto allowed = validation_type_names(kind.name);
      if (std::find(allowed.begin(), allowed.end(), type) == allowed.end())
        r.fail("validation.type", fmt::format("{} is not a validation of a {} case (this kind of case validates as {})",
                                              type, kind.name, fmt::join(allowed, ", ")));
    }
    return kind.make(r);
  }
  r.fail("", "no experiment kind takes this case");  // unreachable: flow takes every case
}

}  // namespace hemosph::app
