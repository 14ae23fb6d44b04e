// SPDX-License-Identifier: MIT
// One coupled step (DESIGN.md section 3): the fluid step, the fluid's forces to the bodies (the
// last evaluation's: the symplectic midpoint), the dynamic bodies' step over the same dt, and
// their kinematics back into the markers. Across ranks every rank advances every free body from
// the marker forces of all ranks (CouplingLayer::collect) and moves the markers in its slab. The step is capped by the
// bodies' coupling limits (Body::max_step). Returns the step taken.
#pragma once
#include <algorithm>
#include <stdexcept>

#include "coupling/coupling_layer.hpp"
#include "fluid/simulation_error.hpp"
#include "fluid/solver.hpp"

namespace hemosph::coupling {

template <int D>
double coupled_step(fluid::Solver<D>& solver, CouplingLayer<D>& layer, double dt_max = 1e300) {
  // Open boundaries convert particles between fluid and buffer after the step (Solver::advance):
  // then the kinds no longer match the evaluation's pairs, and the ledger skips its balance.
  const auto transfers = solver.open_boundary_ledger().transfers;
  const double dt = solver.advance(std::min(dt_max, layer.max_step()));
  layer.collect(solver.particles(), solver.open_boundary_ledger().transfers == transfers, solver.exchange());
  if (layer.has_dynamic_bodies()) {
    try {
      layer.advance(solver.rates_time(), dt, solver.particles());
    } catch (const fluid::SimulationError&) {
      throw;
    } catch (const std::runtime_error& e) {  // a body that cannot take the step: when, and what
      throw fluid::SimulationError(e.what(), solver.time(), solver.step_count());
    }
    if (auto* ranks = solver.exchange()) layer.align_states(*ranks);  // replicated on every rank
    layer.publish(solver.particles());
  }
  return dt;
}

}  // namespace hemosph::coupling
