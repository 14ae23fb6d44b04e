// SPDX-License-Identifier: MIT
#include "fluid/rates.hpp"

#include <omp.h>

#include <cmath>
#include <type_traits>

#include "fluid/boundary/adami_2012.hpp"
#include "fluid/pair_loop.hpp"
#include "fluid/pair_terms/body_force.hpp"
#include "fluid/pair_terms/term_set.hpp"
#include "fluid/pairs_once_loop.hpp"
#include "fluid/parallel.hpp"
#include "fluid/vector_pair_loop.hpp"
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
    if (!p.is_fluid(i) && model.clamp_boundary_density) rho = std::max(rho, model.rho0 - model.boundary_density_slack);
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

// 1 / rho and p / rho^2 of every particle, images included, read by the pair loop instead of
// dividing per pair; for the vector loop also the particles' kinds as doubles (it gathers them).
template <int D>
void fill_workspace(const ParticleSet<D>& p, RatesWorkspace& ws, bool kinds) {
  const auto n_all = static_cast<std::int64_t>(p.n_total);
  ws.inv_density.resize(p.n_total);
  ws.pressure_over_density2.resize(p.n_total);
  ws.fluid_flag.resize(kinds ? p.n_total : 0);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n_all))
  for (std::int64_t k = 0; k < n_all; ++k) {
    const auto j = static_cast<std::size_t>(k);
    ws.inv_density[j] = 1.0 / p.density[j];
    ws.pressure_over_density2[j] = p.pressure[j] * ws.inv_density[j] * ws.inv_density[j];
    if (kinds) ws.fluid_flag[j] = p.is_fluid(j) ? 1.0 : 0.0;
  }
}

template <class Set, class Shape, int D>
RatesStats run_pair_loop(ParticleSet<D>& p, const VerletList<D>& list, const Model<D>& model, const Kernel<Shape, D>& W,
                         double time, const Field<Vec<D>>& viscous_velocity, RatesWorkspace& ws, bool laminar) {
  const Set set = pair_terms::MakeSet<Set, D>::make(model, laminar);
  const pair_terms::BodyForce<D> body_force(model, time);
  const bool parallel = parallel_pairs(p, model);
  if constexpr (!pair_terms::kPairsOnce<Set>) {
    if (list.once()) throw std::logic_error("half neighbour lists for a term set without pair_once");
  }
  if constexpr (std::is_same_v<Set, pair_terms::PlainTerms<D>> || std::is_same_v<Set, pair_terms::LedgerTerms<D>>) {
    if (const auto isa = chosen_vector_isa(model.pair_loop)) {
      fill_workspace(p, ws, true);
      if (*isa == VectorIsa::avx512)
        return vector_pair_loop<VectorIsa::avx512, Set>(p, list, model, W, set, body_force, viscous_velocity, ws,
                                                        parallel);
      return vector_pair_loop<VectorIsa::avx2, Set>(p, list, model, W, set, body_force, viscous_velocity, ws, parallel);
    }
  }
  fill_workspace(p, ws, false);
  if constexpr (pair_terms::kPairsOnce<Set>) {
    if (list.once())
      return pairs_once_loop<pair_terms::ScalarLanes>(p, list, model, W, set, body_force, viscous_velocity, ws,
                                                      parallel);
  }
  return pair_loop<pair_terms::ScalarLanes>(p, list, model, W, set, body_force, viscous_velocity, ws, parallel);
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
        if (pair_terms::plain_terms_suffice(model) && model.track_boundary_force)
          return run_pair_loop<pair_terms::LedgerTerms<D>>(p, list, model, W, time, viscous_velocity, workspace,
                                                           laminar);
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
