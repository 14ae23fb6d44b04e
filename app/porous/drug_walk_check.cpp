// SPDX-License-Identifier: MIT
// `hemosph check` of a drug_particles case: the walk's step and its cost, timed on one trial's
// matrix and starts; with drug_particles.flow, the flow case's own check first (it runs first and
// costs most).
#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include "app/check.hpp"
#include "app/porous/drug_walk.hpp"
#include "app/porous/drug_walk_case.hpp"
#include "app/scene.hpp"
#include "bodies/porous/overlapping_grains.hpp"
#include "fluid/brownian_drug.hpp"

namespace hemosph::app {

using drug_walk::make_matrix;
using drug_walk::read_walk;
using drug_walk::starts;
using drug_walk::Walk;

int check_drug_walk(const CaseReader& reader, std::ostream& out) {
  return with_dimension(reader.dimension(), [&]<int D>() {
    const Walk<D> w = read_walk<D>(reader);
    std::size_t grains = 0;
    double per_move = 0.0, radius = w.grain_radius;
    {
      const auto start = std::chrono::steady_clock::now();
      std::optional<bodies::OverlappingGrains<D>> g;
      if (w.has_matrix)
        g.emplace(make_matrix<D>(w, 0)), grains = g->centres().size();  // (a flow's grains: timed without)
      std::vector<fluid::Vec<D>> x = g ? starts<D>(w, *g, 0) : starts<D>(w, fluid::NoGrains<D>{}, 0);
      fluid::BrownianDrug<D> drug(x, w.pore_diffusivity(), w.drift, w.box, 1);
      const auto t1 = std::chrono::steady_clock::now();
      int steps = 0;
      while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() < 0.5 && steps < 100000) {
        if (g)
          drug.advance(w.dt, *g);
        else
          drug.advance(w.dt, fluid::NoGrains<D>{});
        ++steps;
      }
      per_move = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count() /
                 (steps * static_cast<double>(w.count));
      out << fmt::format("setup {:.2f} s (matrix and starts of one trial)\n",
                         std::chrono::duration<double>(t1 - start).count());
    }
    // After the walk's own timing: the flow's calibration steps leave its threads spinning (the walk
    // then timed 7 us per particle step instead of 0.2).
    if (!w.flow_case.empty()) {
      // The flow case runs first: its own check says what it costs.
      const CaseReader fr(w.flow_case);
      auto flow = build_scene<D>(fr);
      out << fmt::format(
          "drug_particles.flow: {} runs first to its end (its check below); then its velocity{} is "
          "frozen for the walk\n",
          w.flow_case, w.flow_scale != 1.0 ? fmt::format(" times {:g}", w.flow_scale) : "");
      check_scene<D>(fr, *flow, out);  // (its warnings are the flow's, printed there)
      grains = flow->fixed_discs.size(), radius = w.flow_grain_radius;
      out << "the walk (its step may shorten to the flow's peak speed, which the run reports):\n";
    }
    const double steps = w.end / w.dt;
    if (w.flow_porosity < 1.0)
      out << fmt::format(
          "drug particles: {} per trial, {} trials; in the flow's continuum medium (porosity {:g}: "
          "drift = Darcy velocity / {:g}; D / tortuosity {:g} = {:.3g} m^2/s)\n",
          w.count, w.trials, w.flow_porosity, w.flow_porosity, w.tortuosity, w.pore_diffusivity());
    else
      out << fmt::format("drug particles: {} per trial, {} trials; {} grains of radius {:.3g} m per trial\n", w.count,
                         w.trials, grains, radius);
    out << fmt::format("step {:.4g} s ({:.3g} m rms per axis; diffusion limit {:.3g} s{}): {:.0f} steps per trial\n",
                       w.dt, std::sqrt(2.0 * w.pore_diffusivity() * w.dt),
                       w.diffusivity > 0 ? w.step_length * w.step_length / (2.0 * w.pore_diffusivity()) : 0.0,
                       w.drift.norm() > 0 ? fmt::format(", drift {:.3g} m/s limit {:.3g} s", w.drift.norm(),
                                                        w.step_length / w.drift.norm())
                                          : "",
                       steps);
    if (w.force_drift > 0)
      out << fmt::format("force per particle -> drift {:.4g} m/s (Einstein: {:.4g} molecules per particle)\n",
                         w.force_drift, w.molecules);
    const double seconds = per_move * steps * static_cast<double>(w.count) * w.trials;
    out << fmt::format("measured {:.3g} ns per particle step: estimated {:.0f} s ({:.1f} min) for the run\n",
                       per_move * 1e9, seconds, seconds / 60.0);
    return 0;
  });
}

}  // namespace hemosph::app
