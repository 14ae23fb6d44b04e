// SPDX-License-Identifier: MIT
// The rates' pair loop evaluating each pair once (methods.pairs: once): over half lists
// (fluid/neighbours/verlet_list.hpp) each pair's terms add i's share to i's sums and j's share
// (pair_once, fluid/pair_terms/pair.hpp) to j's. The sums stay independent of the thread count:
// the rows run slab by slab (fluid/neighbours/pair_slabs.hpp), each slab by one thread in index
// order, and a slab's rows reach only its own particles and those of the next slab. Shares for its
// own particles go straight into their fields; shares for the next slab's go into that slab's
// buffer (ws.next_slab, written by this slab alone), added after every slab is done. So each
// particle gets its sums in one order on any thread count or schedule (the determinism and restart
// tests hold bit for bit), and the slabs need no colours and one barrier. That order differs from
// the gathering loop's (fluid/pair_loop.hpp): the two agree to round-off, not bit for bit.
// Measured against two colours of slabs written in place (the even slabs side by side, then the
// odd ones; four barriers): dam break 54k, 2 threads, 2.45e6 vs 2.31-2.34e6 particle-steps/s.
//
// Run for the plain term set only (no coupling ledger, Eq. 2-47's pressure, explicit viscosity:
// fluid/pair_terms/term_set.hpp, pairs_once_applies), whose terms all have a pair_once. As in
// fluid/pair_loop.hpp, everything here has internal linkage.
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <tuple>

#include "fluid/pair_loop.hpp"

namespace hemosph::fluid {
namespace {

template <class T, int D>
void settle_term(const T& t, const pair_terms::Self<D>& a, ParticleSet<D>& p) {
  if constexpr (requires { t.settle(a, p); }) t.settle(a, p);
}

// Where the pair sums go, for particles of the run: each particle's fields (null: no term of the
// model writes it) and, for shares from the slab below, its row of `next` (stride values: the
// acceleration, the density rate, then the shifting sums the model keeps).
template <int D>
struct PairSums {
  Vec<D>* acc;
  double* drho;
  Vec<D>* grad_c;
  double* divergence;
  double* conc;
  double* next;
  const std::uint32_t* slab;
  std::size_t n_real;
  int stride;

  PairSums(ParticleSet<D>& p, const PairSlabs<D>& slabs, std::vector<double>& next_slab)
      : acc(p.acceleration.data().data()),
        drho(p.density_rate.data().data()),
        grad_c(p.concentration_gradient.active() ? p.concentration_gradient.data().data() : nullptr),
        divergence(p.position_divergence.active() ? p.position_divergence.data().data() : nullptr),
        conc(p.concentration.active() ? p.concentration.data().data() : nullptr),
        slab(slabs.slabs()),
        n_real(p.n_real),
        stride(D + 1 + (grad_c ? D : 0) + (divergence ? 1 : 0) + (conc ? 1 : 0)) {
    next_slab.resize(n_real * static_cast<std::size_t>(stride));
    next = next_slab.data();
  }
  void zero(std::size_t i) const {
    acc[i] = Vec<D>::Zero();
    drho[i] = 0.0;
    if (grad_c) grad_c[i] = Vec<D>::Zero();
    if (divergence) divergence[i] = 0.0;
    if (conc) conc[i] = 0.0;
  }
  void zero_next(std::size_t i) const { std::fill_n(next + i * stride, stride, 0.0); }
  // j's share as lanes or scalars hand it out: value(c) of component c of the acceleration, the
  // density rate, the gradient and the other sums, in the order of `next`'s rows.
  template <class F>
  void add(std::size_t j, bool from_below, F&& value) const {
    if (from_below) {
      double* row = next + j * stride;
      int k = 0;
      for (int c = 0; c < D; ++c) row[k++] += value.acc(c);
      row[k++] += value.drho();
      if (grad_c)
        for (int c = 0; c < D; ++c) row[k++] += value.grad_c(c);
      if (divergence) row[k++] += value.divergence();
      if (conc) row[k] += value.conc();
      return;
    }
    for (int c = 0; c < D; ++c) acc[j][c] += value.acc(c);
    drho[j] += value.drho();
    if (grad_c)
      for (int c = 0; c < D; ++c) grad_c[j][c] += value.grad_c(c);
    if (divergence) divergence[j] += value.divergence();
    if (conc) conc[j] += value.conc();
  }
  // After every slab: the shares from the slab below, added to particle i's sums.
  void add_next(std::size_t i) const {
    const double* row = next + i * stride;
    int k = 0;
    for (int c = 0; c < D; ++c) acc[i][c] += row[k++];
    drho[i] += row[k++];
    if (grad_c)
      for (int c = 0; c < D; ++c) grad_c[i][c] += row[k++];
    if (divergence) divergence[i] += row[k++];
    if (conc) conc[i] += row[k];
  }
};

// One particle's sums read as add() reads a share.
template <int D>
struct ScalarShare {
  const pair_terms::Sums<D>& s;
  double acc(int c) const { return s.acc[c]; }
  double drho() const { return s.drho; }
  double grad_c(int c) const { return s.grad_c[c]; }
  double divergence() const { return s.divergence; }
  double conc() const { return s.conc; }
};

// Particle i's half row, one candidate at a time: i's shares into s, each j's (of the run) into
// its fields. Returns the pair interactions (two per pair of particles of the run).
template <class Filter, class... Terms, class Shape, int D, class E>
std::uint64_t scalar_pairs_once(const E& env, const VerletList<D>& list, const Kernel<Shape, D>& W, double h,
                                const pair_terms::TermSet<Filter, Terms...>& set, const pair_terms::Self<D>& a,
                                pair_terms::Sums<D>& s, const PairSums<D>& out) {
  const ParticleSet<D>& p = env.p;
  const double eta2_monaghan = 0.01 * h * h;  // Eq. 3-10
  const double r2max = W.radius() * W.radius();
  std::uint64_t pairs = 0;
  for (const std::uint32_t *jp = list.begin(a.i), *row_end = list.end(a.i); jp != row_end; ++jp) {
    pair_terms::Pair<D> b;
    b.j = *jp;
    b.r = a.x - p.position[b.j];
    b.r2 = b.r.squaredNorm();
    if (b.r2 >= r2max) continue;
    b.fluid = p.is_fluid(b.j);
    b.wall = a.fluid != b.fluid;
    b.kernel = set.filter.kernel(b.wall);
    complete_pair(env, a, W, h, eta2_monaghan, b);
    s.mu_max = lane_max(s.mu_max, when(b.kernel, lane_abs(b.mu_ij)));
    pair_terms::Sums<D> r;
    std::apply([&](const auto&... t) { (t.pair_once(env, a, b, s, r), ...); }, set.terms);
    const bool real = b.j < out.n_real;  // an image's share is its source's own pair
    if (real) out.add(b.j, out.slab[b.j] != out.slab[a.i], ScalarShare<D>{r});
    pairs += 1 + real;
  }
  return pairs;
}

// Particle i's half row a register's width at a time: defined by fluid/pair_terms/simd_lanes.hpp.
template <class L, class Filter, class... Terms, class Shape, int D, class E>
std::uint64_t lane_pairs_once(const E& env, const VerletList<D>& list, const Kernel<Shape, D>& W, double h,
                              const pair_terms::TermSet<Filter, Terms...>& set, const double* fluid_flag,
                              const pair_terms::Self<D>& a, pair_terms::Sums<D>& s, const PairSums<D>& out);

template <class L, class Filter, class... Terms, class Shape, int D>
RatesStats pairs_once_loop(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model,
                           const Kernel<Shape, D>& W, const pair_terms::TermSet<Filter, Terms...>& set,
                           const pair_terms::BodyForce<D>& body_force, const Field<Vec<D>>& viscous_velocity,
                           RatesWorkspace& ws, bool parallel) {
  static_assert(std::is_same_v<Filter, pair_terms::EveryPair>, "half lists filter no pairs");
  const pair_terms::Env<Kernel<Shape, D>, D> env{p, ws.inv_density.data(), ws.pressure_over_density2.data(),
                                                 viscous_velocity, W};
  const PairSlabs<D>& slabs = list.slabs();
  const PairSums<D> out(p, slabs, ws.next_slab);
  const auto n = static_cast<std::int64_t>(p.n_real);
  const auto n_slabs = static_cast<std::int64_t>(slabs.count());
  const double h = model.h;
  double max_acc = 0.0, max_mu = 0.0, max_nu = 0.0, max_c = 0.0, max_v = 0.0;
  std::uint64_t pairs = 0;
  ContentionProbe probe;
  choose_pair_schedule();  // the last pass: static, or dynamic while a core is contended
#pragma omp parallel reduction(max : max_acc, max_mu, max_nu, max_c, max_v) reduction(+ : pairs) if (parallel)
  {
    const ContentionProbe::Thread probe_thread(probe);
    // Slabs handed out one at a time (their sizes differ). A slab's thread zeroes its particles'
    // sums and the next slab's buffer, the only ones its rows write.
#pragma omp for schedule(dynamic, 1)
    for (std::int64_t k = 0; k < n_slabs; ++k) {
      const auto slab = static_cast<std::size_t>(k);
      for (const std::uint32_t* ip = slabs.begin(slab); ip != slabs.end(slab); ++ip) out.zero(*ip);
      if (slab + 1 < slabs.count())
        for (const std::uint32_t* ip = slabs.begin(slab + 1); ip != slabs.end(slab + 1); ++ip) out.zero_next(*ip);
      for (const std::uint32_t* ip = slabs.begin(slab); ip != slabs.end(slab); ++ip) {
        const pair_terms::Self<D> a = self_of<D>(env, *ip);
        pair_terms::Sums<D> s;
        std::apply([&](const auto&... t) { (start_term(t, env, a, s), ...); }, set.terms);
        if constexpr (L::width == 1)
          pairs += scalar_pairs_once(env, list, W, h, set, a, s, out);
        else
          pairs += lane_pairs_once<L>(env, list, W, h, set, ws.fluid_flag.data(), a, s, out);
        out.add(a.i, false, ScalarShare<D>{s});  // after the shares of the rows before it
        max_mu = std::max(max_mu, s.mu_max);
      }
    }
#pragma omp for schedule(runtime)
    for (std::int64_t ii = 0; ii < n; ++ii) {
      const auto i = static_cast<std::size_t>(ii);
      if (out.slab[i] > 0) out.add_next(i);
      const pair_terms::Self<D> a = self_of<D>(env, i);
      if (a.fluid) {
        Vec<D>& acc = p.acceleration[i];
        body_force.add(a, acc);
        max_acc = std::max(max_acc, acc.norm());
        max_nu = std::max(max_nu, a.mu / a.rho);
        max_v = std::max(max_v, a.v.norm());
        max_c = std::max(max_c, eos_sound_speed(model.eos, a.rho));
        if (p.position_rate.active()) p.position_rate[i] = a.v;  // the plain set has no XSPH
      }
      std::apply([&](const auto&... t) { (settle_term(t, a, p), ...); }, set.terms);
    }
  }
  probe.finish(parallel ? omp_get_max_threads() : 1);
  return RatesStats{max_acc, max_mu, max_c, max_nu, max_v, pairs};
}

}  // namespace
}  // namespace hemosph::fluid
