// SPDX-License-Identifier: MIT
// Symplectic position-Verlet predictor-corrector, dissertation Eq. 4-7/4-8 in the form used by
// DualSPHysics (Monaghan 2005; Crespo et al. 2015), which also predicts the velocity so that the
// velocity-dependent forces of the corrector are evaluated at the half step:
//   predictor  v' = v^n + dt/2 a^n,  x' = x^n + dt/2 xdot^n,  rho' = rho^n + dt/2 D^n
//   corrector  v^{n+1} = v^n + dt a',  x^{n+1} = x^n + dt (v^n + v^{n+1})/2 + dt (xdot' - v'),
//              rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -dt D'/rho'
// (xdot - v is the XSPH correction, Eq. 3-8). Walls keep their prescribed velocity and move by their
// position_rate; their density follows continuity (dynamic boundary, section 4.5.2), floored at rho0.
// Where no particle holds a position_rate (fluid moves with its velocity, walls stay), the
// corrector's position is x' + dt/2 v^{n+1}, the same x^{n+1} without the start position.
// A solute (fluid/solute_diffusion.hpp) advances by the midpoint rule with the same two evaluations.
#pragma once
#include <algorithm>
#include <cstdint>

#include "fluid/model.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"
#include "fluid/shifting_lind_2012.hpp"

namespace hemosph::fluid::integrators {

template <int D>
void symplectic_predict(ParticleSet<D>& p, const Model<D>& m, double dt) {
  const bool continuity = m.density == DensityModel::continuity;
  const bool rate = p.position_rate.active();
  const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (rate) p.position0[i] = p.position[i];
    p.velocity0[i] = p.velocity[i];
    p.density0[i] = p.density[i];
    if (m.solute) {
      p.solute0[i] = p.solute[i];
      p.solute[i] += 0.5 * dt * p.solute_rate[i];
    }
    if (rate)
      p.position[i] += 0.5 * dt * p.position_rate[i];
    else if (p.is_fluid(i))
      p.position[i] += 0.5 * dt * p.velocity[i];
    if (p.is_fluid(i)) p.velocity[i] += 0.5 * dt * p.acceleration[i];
    if (continuity) {
      double rho = p.density[i] + 0.5 * dt * p.density_rate[i];
      if (!p.is_fluid(i) && m.clamp_boundary_density) rho = std::max(rho, m.rho0 - m.boundary_density_slack);
      p.density[i] = rho;
    }
  }
}

// implicit_viscosity: the acceleration lacks the laminar term, which viscous_acceleration holds
// (the implicit solve's L v'); for boundary particles it is the viscous reaction, added to the
// force they report.
template <int D>
void symplectic_correct(ParticleSet<D>& p, const Model<D>& m, double dt, bool implicit_viscosity = false) {
  const bool continuity = m.density == DensityModel::continuity;
  const bool rate = p.position_rate.active();
  const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (p.is_fluid(i)) {
      const Vec<D> v_half = p.velocity[i];
      if (implicit_viscosity) p.acceleration[i] += p.viscous_acceleration[i];
      p.velocity[i] = p.velocity0[i] + dt * p.acceleration[i];
      if (rate)
        p.position[i] =
            p.position0[i] + (0.5 * dt) * (p.velocity0[i] + p.velocity[i]) + dt * (p.position_rate[i] - v_half);
      else
        p.position[i] += (0.5 * dt) * p.velocity[i];
      if (m.shifting)
        p.position[i] += lind_2012_shift<D>(p.concentration_gradient[i], p.position_divergence[i], p.velocity[i].norm(),
                                            m.h, dt, m.shifting_A, m.shifting_free_surface);
    } else {
      if (rate) p.position[i] = p.position0[i] + dt * p.position_rate[i];
      if (implicit_viscosity) p.acceleration[i] += p.viscous_acceleration[i];
    }
    if (m.solute) p.solute[i] = p.solute0[i] + dt * p.solute_rate[i];  // midpoint rule
    if (continuity) {
      const double eps = -p.density_rate[i] / p.density[i] * dt;
      double rho = p.density0[i] * (2.0 - eps) / (2.0 + eps);
      if (!p.is_fluid(i) && m.clamp_boundary_density) rho = std::max(rho, m.rho0 - m.boundary_density_slack);
      p.density[i] = rho;
    }
  }
}

}  // namespace hemosph::fluid::integrators
