// SPDX-License-Identifier: MIT
#include "fluid/rates.hpp"
#include "fluid/darcy_brinkman.hpp"
#include "fluid/parallel.hpp"
#include "fluid/solute_diffusion.hpp"

#include <cmath>

#include "fluid/boundary/adami_2012.hpp"
#include "fluid/boundary/repulsive_walls.hpp"
#include "fluid/density/fourtakas_2019.hpp"
#include "fluid/density/molteni_colagrossi_2009.hpp"
#include "fluid/viscosity/monaghan_1992.hpp"
#include "fluid/viscosity/monaghan_2005_central.hpp"
#include "fluid/viscosity/morris_1997.hpp"
#include "fluid/viscosity/sps_dalrymple_rogers_2006.hpp"
#include "fluid/xsph.hpp"

namespace hemosph::fluid {
namespace {

// Whether the pair loops of this evaluation are worth a parallel region (see parallel.hpp): the
// lattice neighbour count of the kernel support times the particles.
template <int D>
bool parallel_pairs(const ParticleSet<D>& p, const Model<D>& m) {
  const double s = m.support_radius() / m.dp;
  const double neighbours = D == 2 ? 3.14159 * s * s : 4.18879 * s * s * s;
  return static_cast<double>(p.n_real) * neighbours > kParallelPairs;
}

// Density by kernel summation, Eq. 2-38 (self contribution included).
template <class Shape, int D>
void summation_density(ParticleSet<D>& p, const CellList<D>& cells, const Model<D>& model, const Kernel<Shape, D>& W) {
  const bool walls_in_kernel = kernel_walls(model.wall_model);
  const auto n = static_cast<std::int64_t>(p.n_real);
  const bool parallel = parallel_pairs(p, model);
#pragma omp parallel for schedule(static) if (parallel)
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
void sps_pass(ParticleSet<D>& p, const CellList<D>& cells, const Model<D>& model, const Kernel<Shape, D>& W,
              const Field<Vec<D>>& velocity) {
  const auto n = static_cast<std::int64_t>(p.n_real);
  const bool parallel = parallel_pairs(p, model);
#pragma omp parallel for schedule(static) if (parallel)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!p.is_fluid(i)) {
      p.sps_stress[i] = Mat<D>::Zero();
      continue;
    }
    const Vec<D> xi = p.position[i], vi = velocity[i];
    Mat<D> grad_v = Mat<D>::Zero();
    cells.for_each_neighbour(xi, W.radius(), [&](std::uint32_t j, const Vec<D>& r, double r2) {
      if (j == i) return;
      const Vec<D> gradW = W.gradient_factor(std::sqrt(r2)) * r;
      grad_v -= (p.mass[j] / (0.5 * (p.density[i] + p.density[j]))) * (vi - velocity[j]) * gradW.transpose();
    });
    p.sps_stress[i] = viscosity::sps_stress<D>(grad_v, p.density[i], model.dp, model.sps_smagorinsky, model.sps_blin);
  }
  p.refresh_images(p.sps_stress);
}

// Whether an evaluation needs only the plain terms: continuity or summation, pressure, artificial or
// Morris viscosity, density diffusion, dynamic walls; none of shifting diagnostics, XSPH, SPS, solute,
// ledger tracking, compartments, the central viscous form or the Adami and repulsive walls.
// main_pass<true> is
// compiled with those branches removed (the benchmark scene and most vessel cases take it).
template <int D>
bool plain_terms(const Model<D>& m) {
  return m.wall_model == WallModel::dynamic && m.viscosity != ViscosityModel::laminar_sps &&
         m.viscosity != ViscosityModel::monaghan_2005 && m.xsph_epsilon == 0.0 && !m.shifting && !m.concentration &&
         !m.solute && !m.track_boundary_force && !m.compartments;
}

template <bool Plain, class Shape, int D>
RatesStats main_pass(ParticleSet<D>& p, const CellList<D>& cells, const Model<D>& model, const Kernel<Shape, D>& W,
                     double time, const Field<Vec<D>>& viscous_velocity, RatesWorkspace& ws, bool with_laminar) {
  const double h = model.h;
  const double eta2_monaghan = 0.01 * h * h;  // Eq. 3-10, also the guard of the density diffusion
  const double delta_h_c0 = model.delta * h * model.c0;
  const double eta2 = model.viscosity_eta2 * h * h;
  const bool hydrostatic_correction =
      model.diffusion == DensityDiffusion::fourtakas_2019 && model.gravity.squaredNorm() > 0.0;
  const double inv_c0_squared = 1.0 / (model.c0 * model.c0);
  const Vec<D> drive = model.body_force.at(time);
  const bool artificial = model.viscosity == ViscosityModel::artificial;
  const bool laminar = !artificial && with_laminar;
  // With Plain every feature outside plain_terms() is a compile-time false.
  const bool sps = !Plain && model.viscosity == ViscosityModel::laminar_sps;
  const bool xsph = !Plain && model.xsph_epsilon != 0.0;
  const bool diagnose = !Plain && (model.shifting || model.concentration);
  const bool continuity = model.density == DensityModel::continuity;
  const bool solute = !Plain && model.solute;
  const bool track = !Plain && model.track_boundary_force;
  const bool central = !Plain && model.viscosity == ViscosityModel::monaghan_2005;
  const bool split = !Plain && model.compartments;  // plasma and cytoplasm do not see each other
  // Wall pairs: with kernel walls (dynamic, Adami) the wall particles enter continuity, pressure and
  // artificial viscosity like fluid; with repulsive walls only their own force and the viscosity.
  const bool walls_in_kernel = Plain || kernel_walls(model.wall_model);
  const bool adami = !Plain && model.wall_model == WallModel::adami_2012;
  const auto n = static_cast<std::int64_t>(p.n_real);
  const auto n_all = static_cast<std::int64_t>(p.n_total);
  ws.inv_density.resize(p.n_total);
  ws.pressure_over_density2.resize(p.n_total);
#pragma omp parallel for schedule(static) if (n_all > kParallelParticleLoop)
  for (std::int64_t k = 0; k < n_all; ++k) {
    const auto j = static_cast<std::size_t>(k);
    ws.inv_density[j] = 1.0 / p.density[j];
    ws.pressure_over_density2[j] = p.pressure[j] * ws.inv_density[j] * ws.inv_density[j];
  }
  const double* inv_rho = ws.inv_density.data();
  const double* p_rho2 = ws.pressure_over_density2.data();
  const bool parallel = parallel_pairs(p, model);

  double max_acc = 0.0, max_mu = 0.0, max_nu = 0.0, max_c = 0.0;
  std::uint64_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(max : max_acc, max_mu, max_nu, max_c) reduction(+ : pairs) if (parallel)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const bool fi = p.is_fluid(i);
    const Vec<D> xi = p.position[i], vi = p.velocity[i], vvi = viscous_velocity[i];
    const double rho_i = p.density[i], mu_i = p.viscosity[i];
    const double p_over_rho2_i = p_rho2[i], inv_rho_i = inv_rho[i];
    Vec<D> acc = Vec<D>::Zero(), xsph_sum = Vec<D>::Zero(), grad_c = Vec<D>::Zero(), acc_boundary = Vec<D>::Zero();
    double divergence = 0.0, conc = fi ? p.mass[i] * inv_rho_i * W.value(0.0) : 0.0;
    double drho = 0.0, mu_max_i = 0.0, dsolute = 0.0;
    const double c_i = solute ? p.solute[i] : 0.0;
    std::uint64_t pairs_i = 0;

    cells.for_each_neighbour(xi, W.radius(), [&](std::uint32_t j, const Vec<D>& r, double r2) {
      if (j == i) return;
      const bool fj = p.is_fluid(j);
      if (!fi && !fj) return;                                                 // wall-wall pairs carry nothing
      if (split && fi && fj && p.compartment[i] != p.compartment[j]) return;  // across a membrane
      ++pairs_i;
      const double rr = std::sqrt(r2);
      const Vec<D> gradW = W.gradient_factor(rr) * r;
      const double r_dot_gradW = r.dot(gradW);
      const Vec<D> vij = vi - p.velocity[j];
      const double m_j = p.mass[j];
      const double inv_r2_eta2 = 1.0 / (r2 + eta2_monaghan);

      const bool wall_pair = fi != fj;
      const Vec<D> acc_before = acc;  // for the ledger's record of the boundary pairs' share
      // A wall particle's velocity is that of its surface, which the viscous (no-slip) term sees;
      // continuity and artificial viscosity take the particle's own motion (position_rate), zero
      // for a surface sliding in place: a sliding lid must not compress the fluid at its ends.
      const Vec<D> v_kin =
          wall_pair ? (fi ? Vec<D>(vi - p.position_rate[j]) : Vec<D>(p.position_rate[i] - p.velocity[j])) : vij;
      const double v_dot_r = v_kin.dot(r);
      const double mu_ij = viscosity::monaghan_mu(h, v_dot_r, inv_r2_eta2);
      if (!wall_pair || walls_in_kernel) {
        // Continuity, Eq. 2-43, with density diffusion between fluid particles.
        drho += m_j * v_kin.dot(gradW);
        if (!wall_pair && model.diffusion != DensityDiffusion::none) {
          double drho_ji = p.density[j] - rho_i;
          if (hydrostatic_correction)
            drho_ji -= density::hydrostatic_density_difference<D>(model.rho0, inv_c0_squared, model.gravity, r);
          drho += density::diffusion_term(delta_h_c0, drho_ji, r_dot_gradW, inv_r2_eta2, m_j * inv_rho[j]);
        }
        // Symmetric pressure gradient, Eq. 2-47.
        acc -= (m_j * (p_over_rho2_i + p_rho2[j])) * gradW;
        mu_max_i = std::max(mu_max_i, std::abs(mu_ij));
        if (artificial) {
          const double pi_ij =
              viscosity::monaghan_pi(model.artificial_alpha, model.c0, mu_ij, v_dot_r, 0.5 * (rho_i + p.density[j]));
          acc -= (m_j * pi_ij) * gradW;
        }
      } else {
        // Repulsive walls: the first wall layer pushes the fluid; equal and opposite on the wall.
        const std::size_t b = fi ? j : i;
        if (p.wall_distance[b] < model.dp) {
          const Vec<D> x_fw = fi ? r : Vec<D>(-r);
          const Vec<D> a_fluid =
              model.wall_model == WallModel::lennard_jones
                  ? boundary::lennard_jones<D>(x_fw, r2, model.lj_range > 0.0 ? model.lj_range : model.dp,
                                               model.lj_strength, model.lj_p1, model.lj_p2)
                  : boundary::monaghan_repulsion<D>(x_fw, p.wall_normal[b], p.wall_distance[b], h, model.dp, model.c0,
                                                    model.repulsive_coefficient);
          if (fi)
            acc += a_fluid;
          else
            acc -= (m_j / p.mass[i]) * a_fluid;
        }
      }
      if (laminar) {
        Vec<D> v_visc;
        if (!wall_pair) {
          v_visc = vvi - viscous_velocity[j];
        } else if (adami) {  // the wall's extrapolated no-slip velocity (Adami et al. 2012)
          v_visc = fi ? Vec<D>(vvi - p.noslip_velocity[j]) : Vec<D>(p.noslip_velocity[i] - viscous_velocity[j]);
        } else {  // no-slip of Morris et al. (1997): extrapolate the fluid velocity through the wall surface
          v_visc = vvi - viscous_velocity[j];
          const std::size_t b = fi ? j : i;
          const Vec<D> x_fluid_minus_wall = fi ? r : Vec<D>(-r);
          const double d_fluid = x_fluid_minus_wall.dot(p.wall_normal[b]) - p.wall_distance[b];
          v_visc *= viscosity::morris_noslip_beta(d_fluid, p.wall_distance[b], model.noslip_beta_max);
        }
        const double inv_r2_visc = eta2 == eta2_monaghan ? inv_r2_eta2 : 1.0 / (r2 + eta2);
        if (central)
          acc += (m_j * viscosity::central_coefficient<D>(mu_i, p.viscosity[j], inv_rho_i * inv_rho[j], inv_r2_visc) *
                  v_visc.dot(r)) *
                 gradW;
        else
          acc += (m_j * viscosity::morris_coefficient(mu_i, p.viscosity[j], inv_rho_i * inv_rho[j], r_dot_gradW,
                                                      inv_r2_visc)) *
                 v_visc;
      }
      if (sps && fi && fj)
        acc +=
            m_j * ((p.sps_stress[i] * (inv_rho_i * inv_rho_i) + p.sps_stress[j] * (inv_rho[j] * inv_rho[j])) * gradW);
      if (solute && fi && fj) {
        const double inv_r2_visc = eta2 == eta2_monaghan ? inv_r2_eta2 : 1.0 / (r2 + eta2);
        dsolute += solute::laplacian_term(m_j * inv_rho[j], c_i, p.solute[j], r_dot_gradW, inv_r2_visc);
      }
      if (track && wall_pair) acc_boundary += acc - acc_before;
      if (xsph && fi && fj) xsph_sum -= xsph_weight(model.xsph_epsilon, m_j, rho_i, p.density[j], W.value(rr)) * vij;
      if (diagnose && fi) {  // Eq. 4-11, 4-15 and the kernel sum, walls included
        const double V_j = m_j * inv_rho[j];
        grad_c += V_j * gradW;
        divergence -= V_j * r_dot_gradW;
        conc += V_j * W.value(rr);
      }
    });

    pairs += pairs_i;
    if (fi) {
      acc += model.gravity;
      if (model.inverse_permeability > 0.0 && in_box<D>(xi, model.porous_lo, model.porous_hi))
        acc += darcy_drag<D>(vi, mu_i / rho_i, model.inverse_permeability);
      if (model.body_force.applies(xi)) acc += drive;
      max_acc = std::max(max_acc, acc.norm());
      max_mu = std::max(max_mu, mu_max_i);
      max_nu = std::max(max_nu, mu_i / rho_i);
      max_c = std::max(max_c, eos_sound_speed(model.eos, rho_i));
      p.position_rate[i] = vi + xsph_sum;
    }  // a wall's position_rate is its body's: the owner sets it
    p.acceleration[i] = acc;
    if (track) p.boundary_acceleration[i] = fi ? acc_boundary : Vec<D>::Zero();
    p.density_rate[i] = continuity ? drho : 0.0;
    if (solute) p.solute_rate[i] = fi ? model.solute_diffusivity * dsolute : 0.0;
    if (model.shifting) {
      p.concentration_gradient[i] = grad_c;
      p.position_divergence[i] = fi ? divergence : static_cast<double>(D);
    }
    if (diagnose) p.concentration[i] = fi ? conc : 1.0;
  }
  return RatesStats{max_acc, max_mu, max_c, max_nu, pairs};
}

}  // namespace

template <int D>
RatesStats compute_rates(ParticleSet<D>& p, const CellList<D>& cells, const Model<D>& model, double time,
                         RatesWorkspace& workspace, bool lagged_viscosity, bool laminar) {
  const Field<Vec<D>>& viscous_velocity = lagged_viscosity ? p.velocity0 : p.velocity;
  return std::visit(
      [&](auto shape) {
        using Shape = decltype(shape);
        const Kernel<Shape, D> W(model.h);
        if (model.density == DensityModel::summation) summation_density(p, cells, model, W);
        if (model.wall_model == WallModel::adami_2012)
          boundary::adami_2012_wall_state(p, cells, W, model.eos, model.rho0, eos_pressure(model.eos, model.rho0),
                                          model.body_acceleration(time));
        if (model.viscosity == ViscosityModel::laminar_sps) sps_pass(p, cells, model, W, viscous_velocity);
        if (plain_terms(model)) return main_pass<true>(p, cells, model, W, time, viscous_velocity, workspace, laminar);
        return main_pass<false>(p, cells, model, W, time, viscous_velocity, workspace, laminar);
      },
      model.kernel);
}

template RatesStats compute_rates<2>(ParticleSet<2>&, const CellList<2>&, const Model<2>&, double, RatesWorkspace&,
                                     bool, bool);
template RatesStats compute_rates<3>(ParticleSet<3>&, const CellList<3>&, const Model<3>&, double, RatesWorkspace&,
                                     bool, bool);

}  // namespace hemosph::fluid
