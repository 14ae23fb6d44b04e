// SPDX-License-Identifier: MIT
// The coupling ledger's fluid side (Model::track_boundary_force): the part of a fluid particle's
// acceleration that its wall pairs (the bodies' markers) contributed, so that coupling/ can check
// that the bodies received the opposite. Placed after every term that adds to the acceleration.
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct BoundaryLedger {
  bool on;

  explicit BoundaryLedger(const Model<D>& m) : on(m.track_boundary_force) {}

  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    p.boundary_acceleration.set_active(m.track_boundary_force);
  }

  void before_pair(Sums<D>& s) const {
    if (on) s.acc_pair_start = s.acc;
  }
  template <class E>
  void pair(const E&, const Self<D>&, const Pair<D>& b, Sums<D>& s) const {
    if (on && b.wall) s.acc_boundary += s.acc - s.acc_pair_start;
  }
  void finish(const Self<D>& a, const Sums<D>& s, ParticleSet<D>& p) const {
    if (on) p.boundary_acceleration[a.i] = a.fluid ? s.acc_boundary : Vec<D>::Zero();
  }
};

}  // namespace hemosph::fluid::pair_terms
