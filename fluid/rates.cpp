// SPDX-License-Identifier: MIT
#include "fluid/rates.hpp"

#include <cmath>

#include "fluid/density/fourtakas_2019.hpp"
#include "fluid/density/molteni_colagrossi_2009.hpp"
#include "fluid/viscosity/monaghan_1992.hpp"
#include "fluid/viscosity/morris_1997.hpp"
#include "fluid/viscosity/sps_dalrymple_rogers_2006.hpp"
#include "fluid/xsph.hpp"

namespace hemosph::fluid {
namespace {

// Density by kernel summation, Eq. 2-38 (self contribution included).
template <class Shape, int D>
void summation_density(ParticleSet<D>& p, const CellList<D>& cells, const Model<D>& model, const Kernel<Shape, D>& W) {
  const double r2max = W.radius() * W.radius();
  const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const Vec<D> xi = p.position[i];
    double rho = p.mass[i] * W.value(0.0);
    cells.for_each_candidate(xi, [&](std::uint32_t j) {
      if (j == i) return;
      const double r2 = (xi - p.position[j]).squaredNorm();
      if (r2 < r2max) rho += p.mass[j] * W.value(std::sqrt(r2));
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
  const double r2max = W.radius() * W.radius();
  const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!p.is_fluid(i)) {
      p.sps_stress[i] = Mat<D>::Zero();
      continue;
    }
    const Vec<D> xi = p.position[i], vi = velocity[i];
    Mat<D> grad_v = Mat<D>::Zero();
    cells.for_each_candidate(xi, [&](std::uint32_t j) {
      if (j == i) return;
      const Vec<D> r = xi - p.position[j];
      const double r2 = r.squaredNorm();
      if (r2 >= r2max) return;
      const Vec<D> gradW = W.gradient_factor(std::sqrt(r2)) * r;
      grad_v -= (p.mass[j] / (0.5 * (p.density[i] + p.density[j]))) * (vi - velocity[j]) * gradW.transpose();
    });
    p.sps_stress[i] = viscosity::sps_stress<D>(grad_v, p.density[i], model.dp, model.sps_smagorinsky, model.sps_blin);
  }
  p.refresh_images(p.sps_stress);
}

template <class Shape, int D>
RatesStats main_pass(ParticleSet<D>& p, const CellList<D>& cells, const Model<D>& model, const Kernel<Shape, D>& W,
                     double time, const Field<Vec<D>>& viscous_velocity) {
  const double h = model.h, r2max = W.radius() * W.radius();
  const double delta_h_c0 = model.delta * h * model.c0;
  const double eta2 = model.viscosity_eta2 * h * h;
  const bool hydrostatic_correction =
      model.diffusion == DensityDiffusion::fourtakas_2019 && model.gravity.squaredNorm() > 0.0;
  const double inv_c0_squared = 1.0 / (model.c0 * model.c0);
  const Vec<D> body = model.body_acceleration(time);
  const bool artificial = model.viscosity == ViscosityModel::artificial;
  const bool laminar = !artificial;
  const bool sps = model.viscosity == ViscosityModel::laminar_sps;
  const bool xsph = model.xsph_epsilon != 0.0;
  const bool continuity = model.density == DensityModel::continuity;
  const auto n = static_cast<std::int64_t>(p.n_real);

  double max_acc = 0.0, max_mu = 0.0, max_nu = 0.0, max_c = 0.0;
  std::uint64_t pairs = 0;
#pragma omp parallel for schedule(static) reduction(max : max_acc, max_mu, max_nu, max_c) reduction(+ : pairs)
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const bool fi = p.is_fluid(i);
    const Vec<D> xi = p.position[i], vi = p.velocity[i], vvi = viscous_velocity[i];
    const double rho_i = p.density[i], p_i = p.pressure[i], mu_i = p.viscosity[i];
    const double p_over_rho2_i = p_i / (rho_i * rho_i);
    Vec<D> acc = Vec<D>::Zero(), xsph_sum = Vec<D>::Zero();
    double drho = 0.0, mu_max_i = 0.0;
    std::uint64_t pairs_i = 0;

    cells.for_each_candidate(xi, [&](std::uint32_t j) {
      if (j == i) return;
      const bool fj = p.is_fluid(j);
      if (!fi && !fj) return;  // wall-wall pairs carry nothing
      const Vec<D> r = xi - p.position[j];
      const double r2 = r.squaredNorm();
      if (r2 >= r2max) return;
      ++pairs_i;
      const double rr = std::sqrt(r2);
      const Vec<D> gradW = W.gradient_factor(rr) * r;
      const double r_dot_gradW = r.dot(gradW);
      const Vec<D> vij = vi - p.velocity[j];
      const double m_j = p.mass[j], rho_j = p.density[j];

      // Continuity, Eq. 2-43, with density diffusion between fluid particles.
      drho += m_j * vij.dot(gradW);
      if (fi && fj && model.diffusion != DensityDiffusion::none) {
        double drho_ji = rho_j - rho_i;
        if (hydrostatic_correction)
          drho_ji -= density::hydrostatic_density_difference<D>(model.rho0, inv_c0_squared, model.gravity, r);
        drho += density::diffusion_term(delta_h_c0, drho_ji, r_dot_gradW, r2, h, m_j / rho_j);
      }

      // Symmetric pressure gradient, Eq. 2-47.
      acc -= (m_j * (p_over_rho2_i + p.pressure[j] / (rho_j * rho_j))) * gradW;

      const double v_dot_r = vij.dot(r);
      const double mu_ij = viscosity::monaghan_mu(h, v_dot_r, r2);
      mu_max_i = std::max(mu_max_i, std::abs(mu_ij));
      if (artificial) {
        const double pi_ij = viscosity::monaghan_pi(model.artificial_alpha, model.c0, mu_ij, v_dot_r, 0.5 * (rho_i + rho_j));
        acc -= (m_j * pi_ij) * gradW;
      }
      if (laminar) {
        Vec<D> v_visc = vvi - viscous_velocity[j];
        if (fi != fj) {  // no-slip: extrapolate the fluid velocity through the wall surface
          const std::size_t b = fi ? j : i;
          const Vec<D> x_fluid_minus_wall = fi ? r : Vec<D>(-r);
          const double d_fluid = x_fluid_minus_wall.dot(p.wall_normal[b]) - p.wall_distance[b];
          v_visc *= viscosity::morris_noslip_beta(d_fluid, p.wall_distance[b], model.noslip_beta_max);
        }
        acc += (m_j * viscosity::morris_coefficient(mu_i, p.viscosity[j], rho_i, rho_j, r_dot_gradW, r2, eta2)) * v_visc;
      }
      if (sps && fi && fj)
        acc += m_j * ((p.sps_stress[i] / (rho_i * rho_i) + p.sps_stress[j] / (rho_j * rho_j)) * gradW);
      if (xsph && fi && fj) xsph_sum -= xsph_weight(model.xsph_epsilon, m_j, rho_i, rho_j, W.value(rr)) * vij;
    });

    pairs += pairs_i;
    if (fi) {
      acc += body;
      max_acc = std::max(max_acc, acc.norm());
      max_mu = std::max(max_mu, mu_max_i);
      max_nu = std::max(max_nu, mu_i / rho_i);
      max_c = std::max(max_c, eos_sound_speed(model.eos, rho_i));
      p.position_rate[i] = vi + xsph_sum;
    } else {
      p.position_rate[i] = vi;  // walls move with their prescribed velocity
    }
    p.acceleration[i] = acc;
    p.density_rate[i] = continuity ? drho : 0.0;
  }
  return RatesStats{max_acc, max_mu, max_c, max_nu, pairs};
}

}  // namespace

template <int D>
RatesStats compute_rates(ParticleSet<D>& p, const CellList<D>& cells, const Model<D>& model, double time,
                         bool lagged_viscosity) {
  const Field<Vec<D>>& viscous_velocity = lagged_viscosity ? p.velocity0 : p.velocity;
  return std::visit(
      [&](auto shape) {
        using Shape = decltype(shape);
        const Kernel<Shape, D> W(model.h);
        if (model.density == DensityModel::summation) summation_density(p, cells, model, W);
        if (model.viscosity == ViscosityModel::laminar_sps) sps_pass(p, cells, model, W, viscous_velocity);
        return main_pass(p, cells, model, W, time, viscous_velocity);
      },
      model.kernel);
}

template RatesStats compute_rates<2>(ParticleSet<2>&, const CellList<2>&, const Model<2>&, double, bool);
template RatesStats compute_rates<3>(ParticleSet<3>&, const CellList<3>&, const Model<3>&, double, bool);

}  // namespace hemosph::fluid
