// SPDX-License-Identifier: MIT
// Repulsive walls (fluid/boundary/repulsive_walls.hpp: Lennard-Jones, Eq. 4-18, or Monaghan's
// function, Eq. 4-19..4-21): the first wall layer pushes the fluid; equal and opposite on the wall.
// The wall pairs of repulsive walls carry only this force and the laminar viscosity.
#pragma once
#include "fluid/boundary/repulsive_walls.hpp"
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct RepulsiveWall {
  bool lennard_jones;
  double dp, h, c0;
  double lj_range, lj_strength, lj_p1, lj_p2;
  double coefficient;

  explicit RepulsiveWall(const Model<D>& m)
      : lennard_jones(m.wall_model == WallModel::lennard_jones),
        dp(m.dp),
        h(m.h),
        c0(m.c0),
        lj_range(m.lj_range > 0.0 ? m.lj_range : m.dp),
        lj_strength(m.lj_strength),
        lj_p1(m.lj_p1),
        lj_p2(m.lj_p2),
        coefficient(m.repulsive_coefficient) {}

  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    if (!kernel_walls(m.wall_model)) p.hold_wall_geometry();
  }

  template <class E>
  void pair(const E& e, const Self<D>& a, const Pair<D>& b, Sums<D>& s) const {
    if (!b.wall || b.kernel) return;
    const std::size_t w = a.fluid ? b.j : a.i;  // the wall particle
    if (e.p.wall_distance[w] >= dp) return;
    const Vec<D> x_fw = a.fluid ? b.r : Vec<D>(-b.r);
    const Vec<D> a_fluid = lennard_jones ? boundary::lennard_jones<D>(x_fw, b.r2, lj_range, lj_strength, lj_p1, lj_p2)
                                         : boundary::monaghan_repulsion<D>(
                                               x_fw, e.p.wall_normal[w], e.p.wall_distance[w], h, dp, c0, coefficient);
    if (a.fluid)
      s.acc += a_fluid;
    else
      s.acc -= (b.m_j / e.p.mass[a.i]) * a_fluid;
  }
};

}  // namespace hemosph::fluid::pair_terms
