// SPDX-License-Identifier: MIT
// The coupling ledger: after every gather, the total force the fluid exerted on the bodies (the sum
// of their marker forces) against the total force the bodies exerted on the fluid (each fluid
// particle's acceleration from boundary pairs, boundary_acceleration, times its mass). The pair
// terms are equal and opposite (symmetric pressure Eq. 2-47, Morris viscosity Eq. 3-11, the
// repulsive walls), so the two cancel to round-off; the residual, relative to the sum of the force
// magnitudes, is a probe and a check: a residual far above round-off means a pair term lost its
// symmetry. Sums run in a fixed order (bodies by index, markers by index, fluid by particle index).
// The fluid side needs the field boundary_acceleration (Model::track_boundary_force); without it
// the ledger records the bodies' side only and reports no residual. Immersed bodies (the
// immersed-boundary membranes) are balanced against the force their spread put on the fluid.
// Across ranks (issue 22) each rank sums its own particles and markers, and the sums are added
// over the ranks before the residual is taken: the ledger of the whole flow, on every rank.
#pragma once
#include <cmath>
#include <memory>
#include <vector>

#include "coupling/body.hpp"
#include "fluid/boundary/open_boundary.hpp"
#include "fluid/decomposition/rank_exchange.hpp"
#include "fluid/particles.hpp"

namespace hemosph::coupling {

template <int D>
struct Ledger {
  fluid::Vec<D> on_bodies = fluid::Vec<D>::Zero();  // sum of the fluid's forces on all bodies
  fluid::Vec<D> on_fluid = fluid::Vec<D>::Zero();   // sum of the bodies' forces on the fluid
  double magnitude = 0.0;                           // sum of |marker force| (the scale of the residual)
  bool has_fluid_side = false;
  double max_residual = 0.0;  // over the run

  // |on_bodies + on_fluid| / magnitude (0 when there is no force at all, or no fluid side).
  double residual() const {
    if (!has_fluid_side || magnitude == 0.0) return 0.0;
    return (on_bodies + on_fluid).norm() / magnitude;
  }

  // balance = false: the particles changed kinds since the evaluation (open boundaries' transfers),
  // so only the bodies' side is recorded.
  void record(const fluid::ParticleSet<D>& p, const std::vector<std::unique_ptr<Body<D>>>& bodies, bool balance = true,
              fluid::RankExchange<D>* ranks = nullptr) {
    on_bodies.setZero();
    magnitude = 0.0;
    // Without the boundary pairs' side only the immersed bodies can be balanced.
    const bool pairs_side = p.boundary_acceleration.active() && balance;
    for (const auto& b : bodies)
      if (pairs_side || b->immersed())
        for (const auto& f : b->marker_forces()) {
          on_bodies += f;
          magnitude += f.norm();
        }
    // Open boundaries' buffer particles (fluid/boundary/open_boundary.hpp) act on the fluid as
    // boundary particles of no body: their side is the force the fluid put on them.
    if (pairs_side)
      for (std::size_t i = 0; i < p.n_real; ++i)
        if (!p.is_fluid(i) && (p.body[i] == fluid::kInletBuffer || p.body[i] == fluid::kOutletBuffer)) {
          const fluid::Vec<D> f = p.mass[i] * p.acceleration[i];
          on_bodies += f;
          magnitude += f.norm();
        }
    has_fluid_side = pairs_side;
    on_fluid.setZero();
    if (has_fluid_side)
      for (std::size_t i = 0; i < p.n_real; ++i)
        if (p.is_fluid(i)) on_fluid += p.mass[i] * p.boundary_acceleration[i];
    // Immersed bodies have no boundary pairs: their force on the fluid is what their spread added.
    for (const auto& b : bodies)
      if (b->immersed()) {
        on_fluid += b->force_on_fluid();
        has_fluid_side = true;
      }
    if (ranks) {
      double sums[2 * D + 1];
      for (int a = 0; a < D; ++a) sums[a] = on_bodies[a], sums[D + a] = on_fluid[a];
      sums[2 * D] = magnitude;
      ranks->sum(sums, 2 * D + 1);
      for (int a = 0; a < D; ++a) on_bodies[a] = sums[a], on_fluid[a] = sums[D + a];
      magnitude = sums[2 * D];
    }
    max_residual = std::max(max_residual, residual());
  }
};

template <int D>
fluid::Vec<D> total_momentum(const fluid::ParticleSet<D>& p, const std::vector<std::unique_ptr<Body<D>>>& bodies) {
  fluid::Vec<D> m = fluid::Vec<D>::Zero();
  for (std::size_t i = 0; i < p.n_real; ++i)
    if (p.is_fluid(i)) m += p.mass[i] * p.velocity[i];
  for (const auto& b : bodies) m += b->momentum();
  return m;
}

}  // namespace hemosph::coupling
