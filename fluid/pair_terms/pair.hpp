// SPDX-License-Identifier: MIT
// What the rates' pair loop (fluid/pair_loop.hpp) hands its pair terms: the particle i whose sums are
// gathered (Self), one neighbour j within the kernel support (Pair, with the quantities several
// terms share computed once), the per-particle sums (Sums) and what every term may read (Env).
//
// A pair term is a small struct (one file in this folder, named after its method) with
//   pair(env, self, pair, sums)    its contribution of the pair (j) to particle i's sums;
//   finish(self, sums, particles)  optional: writes its result field of particle i;
//   start(env, self, sums)         optional: the sums' value before the first pair (a self term);
//   before_pair(sums)              optional: called before the pair terms of each pair.
//   activate(model, particles)     optional, static: switches on the optional fields it uses.
// and, to run in the loop that evaluates each pair once (fluid/pairs_once_loop.hpp),
//   pair_once(env, self, pair, sums, reaction)  i's share into sums as pair() adds it, and j's share
//                                  of the same pair into reaction (no pair is seen from j);
//   settle(self, particles)        optional: turns the sums the loop left in i's fields into results.
// Terms run in the order of their term set (fluid/pair_terms/term_set.hpp); that order is the order
// of the floating-point sums, so changing it changes results in the last bits.
//
// Lanes: Self, Pair and Sums hold one pair each (L = ScalarLanes) or one pair per lane of a SIMD
// register (L = SimdLanes<Arch>, fluid/pair_terms/simd_lanes.hpp: the vector pair loop). A term
// whose pair() is a template over L serves both loops with one source: it reads j's fields with
// gather(field, pair), i's with broadcast(pair, value), and writes its sums through the lane
// operations of fluid/lanes.hpp (when(mask, x) in place of an if). Terms whose pair() takes the
// scalar types only run in the scalar loop (the term set of fluid/pair_terms/term_set.hpp says which).
#pragma once
#include <cstddef>
#include <cstdint>

#include "fluid/lanes.hpp"
#include "fluid/particles.hpp"
#include "fluid/vec.hpp"

namespace hemosph::fluid::pair_terms {

// One pair per evaluation: the scalar loop.
struct ScalarLanes {
  static constexpr int width = 1;
  using Real = double;
  using Mask = bool;
  using Active = Always;  // the scalar loop builds pairs within the support only
  using Index = std::uint32_t;
  template <int D>
  using Vector = Vec<D>;
};

// Particle i, read once before its neighbours.
template <int D, class L = ScalarLanes>
struct Self {
  using Real = typename L::Real;
  using Vector = typename L::template Vector<D>;
  std::size_t i = 0;
  bool fluid = true;
  Vector x, v;
  Vector vv;  // the velocity the viscous terms see (v, or the lagged velocity of Verlet)
  Real rho = 0.0, mu = 0.0;
  Real p_over_rho2 = 0.0, inv_rho = 0.0;
  Real m = 0.0;  // mass (the reactions of fluid/pairs_once_loop.hpp)
};

// One neighbour j of i (r = x_i - x_j, 0 < |r| < support), or one per lane. Every field is set by
// the loop before the terms see it (no default values: the pair is built for every neighbour).
template <int D, class L = ScalarLanes>
struct Pair {
  using Lanes = L;
  using Real = typename L::Real;
  using Vector = typename L::template Vector<D>;
  typename L::Index j;
  typename L::Index jD;       // D j: where j's vector fields start (the vector loop's gathers)
  typename L::Active active;  // the lanes holding a neighbour within the support
  typename L::Mask fluid;     // j is a fluid particle
  typename L::Mask wall;      // one of i, j is a boundary particle, the other fluid
  typename L::Mask kernel;    // the pair enters the kernel sums (fluid pairs, and wall pairs of kernel walls)
  Vector r;
  Real r2, rr;   // |r|^2, |r|
  Vector gradW;  // grad_i W_ij
  Real r_dot_gradW;
  Real m_j;
  Real inv_r2_eta2;  // 1 / (r^2 + 0.01 h^2), Eq. 3-10
  Vector vij;        // v_i - v_j
  // The relative velocity continuity and artificial viscosity see: v_ij, but a wall particle's own
  // motion (position_rate) instead of its surface velocity (zero for a surface sliding in place).
  Vector v_kin;
  Real v_dot_r;  // v_kin . r
  Real mu_ij;    // Eq. 3-10, also the time-step limit's Eq. 4-2
};

// Particle i's sums over its neighbours.
template <int D, class L = ScalarLanes>
struct Sums {
  using Real = typename L::Real;
  using Vector = typename L::template Vector<D>;
  Vector acc = Vector::Zero();           // dv_i/dt
  Vector xsph = Vector::Zero();          // the XSPH correction of dx_i/dt
  Vector grad_c = Vector::Zero();        // concentration gradient (shifting)
  Vector acc_boundary = Vector::Zero();  // the boundary pairs' share of acc (coupling ledger)
  Vector acc_pair_start = Vector::Zero();
  Real drho = 0.0;        // drho_i/dt
  Real divergence = 0.0;  // divergence of position (shifting)
  Real conc = 0.0;        // kernel sum C_i
  Real dsolute = 0.0;     // dC_i/dt / D of the solute
  Real mu_max = 0.0;      // max |mu_ij| of the kernel pairs
};

// Neighbour j's value of a field, and particle i's value as the pair's lanes hold it (scalar loop).
template <int D, class T>
const T& gather(const Field<T>& f, const Pair<D>& b) {
  return f[b.j];
}
template <int D>
double gather(const double* f, const Pair<D>& b) {
  return f[b.j];
}
template <int D, class T>
const T& broadcast(const Pair<D>&, const T& x) {
  return x;
}

// What every term may read: the particles, the per-particle 1/rho and p/rho^2 of this evaluation,
// the velocity the viscous terms see, and the kernel.
template <class Kernel, int D>
struct Env {
  const ParticleSet<D>& p;
  const double* inv_rho;
  const double* p_rho2;
  const Field<Vec<D>>& viscous_velocity;
  const Kernel& W;
};

}  // namespace hemosph::fluid::pair_terms
