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

  // Per lane in the vector loop: a lane's sums hold its own pairs only.
  template <class L>
  void before_pair(Sums<D, L>& s) const {
    if (on) s.acc_pair_start = s.acc;
  }
  template <class E, class L>
  void pair(const E&, const Self<D, L>&, const Pair<D, L>& b, Sums<D, L>& s) const {
    using V = typename L::template Vector<D>;
    if (on && any_lane(b.wall)) s.acc_boundary += select(b.wall, V(s.acc - s.acc_pair_start), V(V::Zero()));
  }
  void finish(const Self<D>& a, const Sums<D>& s, ParticleSet<D>& p) const {
    if (on) p.boundary_acceleration[a.i] = a.fluid ? s.acc_boundary : Vec<D>::Zero();
  }
};

}  // namespace hemosph::fluid::pair_terms
