// SPDX-License-Identifier: MIT
#include "fluid/rates.hpp"
#include "fluid/parallel.hpp"

#include <omp.h>

#include <cmath>

#include "fluid/boundary/adami_2012.hpp"
#include "fluid/pair_terms/body_force.hpp"
#include "fluid/pair_terms/term_set.hpp"
#include "fluid/viscosity/monaghan_1992.hpp"
#include "fluid/viscosity/sps_dalrymple_rogers_2006.hpp"

namespace hemosph::fluid {
namespace {

// Whether the pair loops of this evaluation are worth a parallel region (see parallel.hpp): the
// lattice neighbour count of the kernel support times the particles.
template <int D>
bool parallel_pairs(const ParticleSet<D>& p, const Model<D>& m) {
  const double s = m.support_radius() / m.dp;
  const double neighbours = D == 2 ? 3.14159 * s * s : 4.18879 * s * s * s;
  return parallel_pair_loop(static_cast<std::int64_t>(p.n_real), neighbours);
}

// Density by kernel summation, Eq. 2-38 (self contribution included).
template <class Shape, int D>
void summation_density(ParticleSet<D>& p, const CellList<D>& cells, const Model<D>& model, const Kernel<Shape, D>& W) {
  const bool walls_in_kernel = kernel_walls(model.wall_model);
  const auto n = static_cast<std::int64_t>(p.n_real);
  const bool parallel = parallel_pairs(p, model);
  choose_pair_schedule();
#pragma omp parallel for schedule(runtime) if (parallel)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const Vec<D> xi = p.position[i];
    double rho = 0.0;  // the particle's own entry (r = 0) is included
    cells.for_each_neighbour(xi, W.radius(), [&](std::uint32_t j, const Vec<D>&, double r2) {
      if (model.compartments && p.is_fluid(i) && p.is_fluid(j) && p.compartment[i] != p.compartment[j]) return;
      if (walls_in_kernel || p.is_fluid(j))
        rho += p.mass[j] * W.value(std::sqrt(r2));  // repulsive walls: no kernel mass
    });
    if (!p.is_fluid(i) && model.clamp_boundary_density) rho = std::max(rho, model.rho0);
    p.density[i] = rho;
    p.pressure[i] = eos_pressure(model.eos, rho);
  }
  p.refresh_images(p.density);
  p.refresh_images(p.pressure);
}

// Sub-particle-scale stress from the velocity gradient of Eq. 3-5 (fluid particles; walls carry none).
template <class Shape, int D>
void sps_pass(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model, const Kernel<Shape, D>& W,
              const Field<Vec<D>>& velocity) {
  const auto n = static_cast<std::int64_t>(p.n_real);
  const bool parallel = parallel_pairs(p, model);
  choose_pair_schedule();
#pragma omp parallel for schedule(runtime) if (parallel)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!p.is_fluid(i)) {
      p.sps_stress[i] = Mat<D>::Zero();
      continue;
    }
    const Vec<D> vi = velocity[i];
    Mat<D> grad_v = Mat<D>::Zero();
    list.for_each_neighbour(p, i, W.radius(), [&](std::uint32_t j, const Vec<D>& r, double r2) {
      const Vec<D> gradW = W.gradient_factor(std::sqrt(r2)) * r;
      grad_v -= (p.mass[j] / (0.5 * (p.density[i] + p.density[j]))) * (vi - velocity[j]) * gradW.transpose();
    });
    p.sps_stress[i] = viscosity::sps_stress<D>(grad_v, p.density[i], model.dp, model.sps_smagorinsky, model.sps_blin);
  }
  p.refresh_images(p.sps_stress);
}

// Calls each term's optional hook.
template <class T, class... A>
void start_term(const T& t, A&&... a) {
  if constexpr (requires { t.start(a...); }) t.start(a...);
}
template <class T, int D>
void before_pair(const T& t, pair_terms::Sums<D>& s) {
  if constexpr (requires { t.before_pair(s); }) t.before_pair(s);
}
template <class T, int D>
void finish_term(const T& t, const pair_terms::Self<D>& a, const pair_terms::Sums<D>& s, ParticleSet<D>& p) {
  if constexpr (requires { t.finish(a, s, p); }) t.finish(a, s, p);
}

// 1 / rho and p / rho^2 of every particle, images included, read by the pair loop instead of dividing per pair.
template <int D>
void fill_workspace(const ParticleSet<D>& p, RatesWorkspace& ws) {
  const auto n_all = static_cast<std::int64_t>(p.n_total);
  ws.inv_density.resize(p.n_total);
  ws.pressure_over_density2.resize(p.n_total);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n_all))
  for (std::int64_t k = 0; k < n_all; ++k) {
    const auto j = static_cast<std::size_t>(k);
    ws.inv_density[j] = 1.0 / p.density[j];
    ws.pressure_over_density2[j] = p.pressure[j] * ws.inv_density[j] * ws.inv_density[j];
  }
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
  a.mu = p.viscosity[i];
  a.p_over_rho2 = env.p_rho2[i];
  a.inv_rho = env.inv_rho[i];
  return a;
}

// The pair loop: for each particle of the run, the pair terms of its term set over its neighbours
// (the listed candidates within the support now; fluid/pair_terms/), then the body forces, the
// time-step figures and the terms' results.
template <class Filter, class... Terms, class Shape, int D>
RatesStats pair_loop(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model, const Kernel<Shape, D>& W,
                     const pair_terms::TermSet<Filter, Terms...>& set, const pair_terms::BodyForce<D>& body_force,
                     const Field<Vec<D>>& viscous_velocity, RatesWorkspace& ws) {
  fill_workspace(p, ws);
  const pair_terms::Env<Kernel<Shape, D>, D> env{p, ws.inv_density.data(), ws.pressure_over_density2.data(),
                                                 viscous_velocity, W};
  const double h = model.h;
  const double eta2_monaghan = 0.01 * h * h;  // Eq. 3-10, also the guard of the density diffusion
  const double r2max = W.radius() * W.radius();
  const bool parallel = parallel_pairs(p, model);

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
      std::uint64_t pairs_i = 0;

      for (const std::uint32_t *jp = list.begin(i), *row_end = list.end(i); jp != row_end; ++jp) {
        const std::uint32_t j = *jp;  // no wall-wall pairs are listed
        const Vec<D> r = a.x - p.position[j];
        const double r2 = r.squaredNorm();
        if (r2 >= r2max) continue;
        const bool fj = p.is_fluid(j);
        if (set.filter.skip(p, i, j, a.fluid, fj)) continue;
        ++pairs_i;
        pair_terms::Pair<D> b;
        b.j = j;
        b.fluid = fj;
        b.wall = a.fluid != b.fluid;
        b.kernel = set.filter.kernel(b.wall);
        b.r = r;
        b.r2 = r2;
        b.rr = std::sqrt(r2);
        b.gradW = W.gradient_factor(b.rr) * r;
        b.r_dot_gradW = r.dot(b.gradW);
        b.vij = a.v - p.velocity[j];
        b.m_j = p.mass[j];
        b.inv_r2_eta2 = 1.0 / (r2 + eta2_monaghan);
        b.v_kin =
            b.wall ? (a.fluid ? Vec<D>(a.v - p.position_rate[j]) : Vec<D>(p.position_rate[i] - p.velocity[j])) : b.vij;
        b.v_dot_r = b.v_kin.dot(r);
        b.mu_ij = viscosity::monaghan_mu(h, b.v_dot_r, b.inv_r2_eta2);
        if (b.kernel) s.mu_max = std::max(s.mu_max, std::abs(b.mu_ij));
        std::apply([&](const auto&... t) { (before_pair(t, s), ...); }, set.terms);
        std::apply([&](const auto&... t) { (t.pair(env, a, b, s), ...); }, set.terms);
      }

      pairs += pairs_i;
      if (a.fluid) {
        body_force.add(a, s.acc);
        max_acc = std::max(max_acc, s.acc.norm());
        max_mu = std::max(max_mu, s.mu_max);
        max_nu = std::max(max_nu, a.mu / a.rho);
        max_v = std::max(max_v, a.v.norm());
        max_c = std::max(max_c, eos_sound_speed(model.eos, a.rho));
        p.position_rate[i] = a.v + s.xsph;
      }  // a wall's position_rate is its body's: the owner sets it
      p.acceleration[i] = s.acc;
      std::apply([&](const auto&... t) { (finish_term(t, a, s, p), ...); }, set.terms);
    };
    list.for_each_of_this_thread(contended, particle);
  }
  probe.finish(parallel ? omp_get_max_threads() : 1);
  return RatesStats{max_acc, max_mu, max_c, max_nu, max_v, pairs};
}

template <class Set, class Shape, int D>
RatesStats run_pair_loop(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model, const Kernel<Shape, D>& W,
                         double time, const Field<Vec<D>>& viscous_velocity, RatesWorkspace& ws, bool laminar) {
  const Set set = pair_terms::MakeSet<Set, D>::make(model, laminar);
  return pair_loop(p, list, model, W, set, pair_terms::BodyForce<D>(model, time), viscous_velocity, ws);
}

}  // namespace

template <int D>
RatesStats compute_rates(ParticleSet<D>& p, const CellList<D>& cells, const VerletList<D>& list, const Model<D>& model,
                         double time, RatesWorkspace& workspace, bool lagged_viscosity, bool laminar) {
  const Field<Vec<D>>& viscous_velocity = lagged_viscosity ? p.velocity0 : p.velocity;
  return std::visit(
      [&](auto shape) {
        using Shape = decltype(shape);
        const Kernel<Shape, D> W(model.h);
        if (model.density == DensityModel::summation) summation_density(p, cells, model, W);
        if (model.wall_model == WallModel::adami_2012)
          boundary::adami_2012_wall_state(p, list, W, model.eos, model.rho0, eos_pressure(model.eos, model.rho0),
                                          model.body_acceleration(time));
        if (model.viscosity == ViscosityModel::laminar_sps) sps_pass(p, list, model, W, viscous_velocity);
        if (pair_terms::plain_terms_suffice(model))
          return run_pair_loop<pair_terms::PlainTerms<D>>(p, list, model, W, time, viscous_velocity, workspace,
                                                          laminar);
        return run_pair_loop<pair_terms::AllTerms<D>>(p, list, model, W, time, viscous_velocity, workspace, laminar);
      },
      model.kernel);
}

template RatesStats compute_rates<2>(ParticleSet<2>&, const CellList<2>&, const VerletList<2>&, const Model<2>&, double,
                                     RatesWorkspace&, bool, bool);
template RatesStats compute_rates<3>(ParticleSet<3>&, const CellList<3>&, const VerletList<3>&, const Model<3>&, double,
                                     RatesWorkspace&, bool, bool);

}  // namespace hemosph::fluid
