// SPDX-License-Identifier: MIT
// What the rates' pair loop (fluid/rates.cpp) hands its pair terms: the particle i whose sums are
// gathered (Self), one neighbour j within the kernel support (Pair, with the quantities several
// terms share computed once), the per-particle sums (Sums) and what every term may read (Env).
//
// A pair term is a small struct (one file in this folder, named after its method) with
//   pair(env, self, pair, sums)    its contribution of the pair (j) to particle i's sums;
//   finish(self, sums, particles)  optional: writes its result field of particle i;
//   start(env, self, sums)         optional: the sums' value before the first pair (a self term);
//   before_pair(sums)              optional: called before the pair terms of each pair.
//   activate(model, particles)     optional, static: switches on the optional fields it uses.
// Terms run in the order of their term set (fluid/pair_terms/term_set.hpp); that order is the order
// of the floating-point sums, so changing it changes results in the last bits.
#pragma once
#include <cstddef>
#include <cstdint>

#include "fluid/particles.hpp"
#include "fluid/vec.hpp"

namespace hemosph::fluid::pair_terms {

// Particle i, read once before its neighbours.
template <int D>
struct Self {
  std::size_t i = 0;
  bool fluid = true;
  Vec<D> x, v;
  Vec<D> vv;  // the velocity the viscous terms see (v, or the lagged velocity of Verlet)
  double rho = 0.0, mu = 0.0;
  double p_over_rho2 = 0.0, inv_rho = 0.0;
};

// One neighbour j of i (r = x_i - x_j, 0 < |r| < support). Every field is set by the loop before
// the terms see it (no default values: the pair is built for every neighbour).
template <int D>
struct Pair {
  std::uint32_t j;
  bool fluid;   // j is a fluid particle
  bool wall;    // one of i, j is a boundary particle, the other fluid
  bool kernel;  // the pair enters the kernel sums (fluid pairs, and wall pairs of kernel walls)
  Vec<D> r;
  double r2, rr;  // |r|^2, |r|
  Vec<D> gradW;   // grad_i W_ij
  double r_dot_gradW;
  double m_j;
  double inv_r2_eta2;  // 1 / (r^2 + 0.01 h^2), Eq. 3-10
  Vec<D> vij;          // v_i - v_j
  // The relative velocity continuity and artificial viscosity see: v_ij, but a wall particle's own
  // motion (position_rate) instead of its surface velocity (zero for a surface sliding in place).
  Vec<D> v_kin;
  double v_dot_r;  // v_kin . r
  double mu_ij;    // Eq. 3-10, also the time-step limit's Eq. 4-2
};

// Particle i's sums over its neighbours.
template <int D>
struct Sums {
  Vec<D> acc = Vec<D>::Zero();           // dv_i/dt
  Vec<D> xsph = Vec<D>::Zero();          // the XSPH correction of dx_i/dt
  Vec<D> grad_c = Vec<D>::Zero();        // concentration gradient (shifting)
  Vec<D> acc_boundary = Vec<D>::Zero();  // the boundary pairs' share of acc (coupling ledger)
  Vec<D> acc_pair_start = Vec<D>::Zero();
  double drho = 0.0;        // drho_i/dt
  double divergence = 0.0;  // divergence of position (shifting)
  double conc = 0.0;        // kernel sum C_i
  double dsolute = 0.0;     // dC_i/dt / D of the solute
  double mu_max = 0.0;      // max |mu_ij| of the kernel pairs
};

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
