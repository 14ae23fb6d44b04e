// SPDX-License-Identifier: MIT
// The rates' pair loop: for each particle of the run, the pair terms of its term set over its
// neighbours (the listed candidates within the support; fluid/pair_terms/), then the body forces,
// the time-step figures and the terms' results. One source for two loops (fluid/pair_terms/pair.hpp):
//   ScalarLanes: one candidate at a time, the reference path, every term set;
//   SimdLanes<Arch>: the candidates of a particle a register's width at a time (AVX2: 4, AVX-512:
//     8 doubles), gathered from the particle fields, lanes beyond the support or past the row's
//     end masked out; the sums kept per lane and added up at the particle's end. Compiled in its own
//     file per instruction set (fluid/vector_pair_loop_isa.cpp), for the term sets whose terms are
//     written over lanes and whose filter is EveryPair.
// Both keep each particle's sums in a fixed order (its row's order), so results do not depend on the
// thread count; the two loops differ from each other in the order of the sums (last bits).
// fluid/pairs_once_loop.hpp is the third: each pair once, over half lists, for the terms that have a
// pair_once.
//
// Everything here has internal linkage: the instruction-set files compile it with their own flags,
// and no copy of it may be shared with code compiled for the baseline x86-64.
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <tuple>

#include "fluid/eos/eos.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/model.hpp"
#include "fluid/neighbours/verlet_list.hpp"
#include "fluid/pair_terms/body_force.hpp"
#include "fluid/pair_terms/term_set.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"
#include "fluid/rates.hpp"
#include "fluid/viscosity/monaghan_1992.hpp"

namespace hemosph::fluid {
namespace {

// Calls each term's optional hook.
template <class T, class... A>
void start_term(const T& t, A&&... a) {
  if constexpr (requires { t.start(a...); }) t.start(a...);
}
template <class T, class S>
void before_pair(const T& t, S& s) {
  if constexpr (requires { t.before_pair(s); }) t.before_pair(s);
}
template <class T, int D>
void finish_term(const T& t, const pair_terms::Self<D>& a, const pair_terms::Sums<D>& s, ParticleSet<D>& p) {
  if constexpr (requires { t.finish(a, s, p); }) t.finish(a, s, p);
}

// Particle i's own state, as the pair terms read it.
template <int D, class E>
pair_terms::Self<D> self_of(const E& env, std::size_t i) {
  const ParticleSet<D>& p = env.p;
  pair_terms::Self<D> a;
  a.i = i;
  a.fluid = p.is_fluid(i);
  a.x = p.position[i];
  a.v = p.velocity[i];
  a.vv = env.viscous_velocity[i];
  a.rho = p.density[i];
  a.mu = p.viscosity.active() ? p.viscosity[i] : 0.0;  // held where a term reads it (Solver)
  a.p_over_rho2 = env.p_rho2[i];
  a.inv_rho = env.inv_rho[i];
  a.m = p.mass[i];
  return a;
}

// Particle i's neighbours a register's width at a time, into s: defined by
// fluid/pair_terms/simd_lanes.hpp, in the files that compile the vector loop.
template <class L, class Filter, class... Terms, class Shape, int D, class E>
std::uint64_t lane_neighbours(const E& env, const VerletList<D>& list, const Kernel<Shape, D>& W, double h,
                              const pair_terms::TermSet<Filter, Terms...>& set, const double* fluid_flag,
                              const pair_terms::Self<D>& a, pair_terms::Sums<D>& s);

// What a pair's terms share, from b.r, b.r2 and b.wall (set by the loop) and j's fields. Inlined:
// out of line, the pair went through memory (the scalar loop 20 % slower).
template <class L, class Shape, int D, class E>
[[gnu::always_inline]] inline void complete_pair(const E& env, const pair_terms::Self<D, L>& a,
                                                 const Kernel<Shape, D>& W, double h, double eta2_monaghan,
                                                 pair_terms::Pair<D, L>& b) {
  using V = typename L::template Vector<D>;
  const ParticleSet<D>& p = env.p;
  b.rr = lane_sqrt(b.r2);
  b.gradW = W.gradient_factor(b.rr) * b.r;
  b.r_dot_gradW = dot(b.r, b.gradW);
  b.vij = a.v - gather(p.velocity, b);
  b.m_j = gather(p.mass, b);
  b.inv_r2_eta2 = 1.0 / (b.r2 + eta2_monaghan);
  b.v_kin = b.vij;
  if (any_lane(b.wall)) {
    // A wall particle's own motion; without position_rate walls stay (ParticleSet::motion).
    const V v_wall = p.position_rate.active()
                         ? (a.fluid ? V(a.v - gather(p.position_rate, b))
                                    : V(broadcast(b, p.position_rate[a.i]) - gather(p.velocity, b)))
                         : (a.fluid ? V(a.v) : V(-gather(p.velocity, b)));
    b.v_kin = select(b.wall, v_wall, b.vij);
  }
  b.v_dot_r = dot(b.v_kin, b.r);
  b.mu_ij = viscosity::monaghan_mu(h, b.v_dot_r, b.inv_r2_eta2);
}

// Particle i's neighbours one at a time, into s.
template <class Filter, class... Terms, class Shape, int D, class E>
std::uint64_t scalar_neighbours(const E& env, const VerletList<D>& list, const Kernel<Shape, D>& W, double h,
                                const pair_terms::TermSet<Filter, Terms...>& set, const pair_terms::Self<D>& a,
                                pair_terms::Sums<D>& s) {
  const ParticleSet<D>& p = env.p;
  const double eta2_monaghan = 0.01 * h * h;  // Eq. 3-10, also the guard of the density diffusion
  const double r2max = W.radius() * W.radius();
  std::uint64_t pairs = 0;
  for (const std::uint32_t *jp = list.begin(a.i), *row_end = list.end(a.i); jp != row_end; ++jp) {
    pair_terms::Pair<D> b;
    b.j = *jp;  // no wall-wall pairs are listed
    b.r = a.x - p.position[b.j];
    b.r2 = b.r.squaredNorm();
    if (b.r2 >= r2max) continue;
    b.fluid = p.is_fluid(b.j);
    if (set.filter.skip(p, a.i, b.j, a.fluid, b.fluid)) continue;
    ++pairs;
    b.wall = a.fluid != b.fluid;
    b.kernel = set.filter.kernel(b.wall);
    complete_pair(env, a, W, h, eta2_monaghan, b);
    s.mu_max = lane_max(s.mu_max, when(b.kernel, lane_abs(b.mu_ij)));
    std::apply([&](const auto&... t) { (before_pair(t, s), ...); }, set.terms);
    std::apply([&](const auto&... t) { (t.pair(env, a, b, s), ...); }, set.terms);
  }
  return pairs;
}

// The loop over the particles of this thread (VerletList::for_each_of_this_thread). L: the lanes
// of the neighbour loop (ScalarLanes, or a SimdLanes with its lane_neighbours in scope).
template <class L, class Filter, class... Terms, class Shape, int D>
RatesStats pair_loop(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model, const Kernel<Shape, D>& W,
                     const pair_terms::TermSet<Filter, Terms...>& set, const pair_terms::BodyForce<D>& body_force,
                     const Field<Vec<D>>& viscous_velocity, RatesWorkspace& ws, bool parallel) {
  const pair_terms::Env<Kernel<Shape, D>, D> env{p, ws.inv_density.data(), ws.pressure_over_density2.data(),
                                                 viscous_velocity, W};
  const double h = model.h;
  double max_acc = 0.0, max_mu = 0.0, max_nu = 0.0, max_c = 0.0, max_v = 0.0;
  std::uint64_t pairs = 0;
  ContentionProbe probe;  // did each thread have its core (parallel.hpp)
  const bool contended = g_cores_contended.load(std::memory_order_relaxed);
#pragma omp parallel reduction(max : max_acc, max_mu, max_nu, max_c, max_v) reduction(+ : pairs) if (parallel)
  {
    const ContentionProbe::Thread probe_thread(probe);
    auto particle = [&](std::size_t i) {
      const pair_terms::Self<D> a = self_of<D>(env, i);
      pair_terms::Sums<D> s;
      std::apply([&](const auto&... t) { (start_term(t, env, a, s), ...); }, set.terms);
      if constexpr (L::width == 1)
        pairs += scalar_neighbours(env, list, W, h, set, a, s);
      else
        pairs += lane_neighbours<L>(env, list, W, h, set, ws.fluid_flag.data(), a, s);
      if (a.fluid) {
        body_force.add(a, s.acc);
        max_acc = std::max(max_acc, s.acc.norm());
        max_mu = std::max(max_mu, s.mu_max);
        max_nu = std::max(max_nu, a.mu / a.rho);
        max_v = std::max(max_v, a.v.norm());
        max_c = std::max(max_c, eos_sound_speed(model.eos, a.rho));
        if (p.position_rate.active()) p.position_rate[i] = a.v + s.xsph;
      }  // a wall's position_rate is its body's: the owner sets it
      p.acceleration[i] = s.acc;
      std::apply([&](const auto&... t) { (finish_term(t, a, s, p), ...); }, set.terms);
    };
    list.for_each_of_this_thread(contended, particle);
  }
  probe.finish(parallel ? omp_get_max_threads() : 1);
  return RatesStats{max_acc, max_mu, max_c, max_nu, max_v, pairs};
}

}  // namespace
}  // namespace hemosph::fluid
