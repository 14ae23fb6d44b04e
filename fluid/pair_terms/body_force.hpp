// SPDX-License-Identifier: MIT
// The per-particle accelerations of a fluid particle that have no pair: gravity, the Darcy drag of
// a porous continuum (fluid/darcy_brinkman.hpp) and the driving body force (Model::body_force, the
// pressure-gradient substitute, pulsatile: DESIGN.md section 4).
#pragma once
#include "fluid/darcy_brinkman.hpp"
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct BodyForce {
  Vec<D> gravity, drive;
  double inverse_permeability;
  Vec<D> porous_lo, porous_hi;
  const Forcing<D>& forcing;

  BodyForce(const Model<D>& m, double time)
      : gravity(m.gravity),
        drive(m.body_force.at(time)),
        inverse_permeability(m.inverse_permeability),
        porous_lo(m.porous_lo),
        porous_hi(m.porous_hi),
        forcing(m.body_force) {}

  // Inlined wherever used: the vector pair loop's files (fluid/pair_loop.hpp) must not emit a copy.
  [[gnu::always_inline]] void add(const Self<D>& a, Vec<D>& acc) const {
    acc += gravity;
    if (inverse_permeability > 0.0 && in_box<D>(a.x, porous_lo, porous_hi))
      acc += darcy_drag<D>(a.v, a.mu / a.rho, inverse_permeability);
    if (forcing.applies(a.x)) acc += drive;
  }
};

}  // namespace hemosph::fluid::pair_terms
