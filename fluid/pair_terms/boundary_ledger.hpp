// SPDX-License-Identifier: MIT
// The coupling ledger's fluid side (Model::track_boundary_force): the part of a fluid particle's
// acceleration that its wall pairs (the bodies' markers) contributed, so that coupling/ can check
// that the bodies received the opposite. Placed after every term that adds to the acceleration.
// Under incompressible SPH a boundary particle feels the pressure in the symmetric form, its pairs'
// difference-form reaction plus the share of the fluid pairs' residual that those pairs stand for
// (pair_terms/pressure_gradient.hpp, pressure/ppe_cummins_rudman_1999.cpp): the fluid's side is
// then its wall pairs in the symmetric form, -sum_w V_w (p_i + p_w) / rho_i grad W, the difference
// form it felt plus 2 V_w p_i / rho_i grad W.
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct BoundaryLedger {
  bool on;
  bool difference;  // incompressible SPH's difference-form pressure

  explicit BoundaryLedger(const Model<D>& m)
      : on(m.track_boundary_force), difference(m.integrator == IntegratorKind::isph) {}

  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    p.boundary_acceleration.set_active(m.track_boundary_force);
  }

  // Per lane in the vector loop: a lane's sums hold its own pairs only.
  template <class L>
  void before_pair(Sums<D, L>& s) const {
    if (on) s.acc_pair_start = s.acc;
  }
  template <class E, class L>
  void pair(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s) const {
    using V = typename L::template Vector<D>;
    if (!on || !any_lane(b.wall)) return;
    V f = s.acc - s.acc_pair_start;
    if (difference && a.fluid) {
      const double p_i = e.p.pressure[a.i];
      f -= when(b.kernel, (2.0 * p_i) * b.m_j * gather(e.inv_rho, b) * a.inv_rho) * b.gradW;
    }
    s.acc_boundary += select(b.wall, f, V(V::Zero()));
  }
  void finish(const Self<D>& a, const Sums<D>& s, ParticleSet<D>& p) const {
    if (on) p.boundary_acceleration[a.i] = a.fluid ? s.acc_boundary : Vec<D>::Zero();
  }
};

}  // namespace hemosph::fluid::pair_terms
