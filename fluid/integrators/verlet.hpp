// SPDX-License-Identifier: MIT
// Verlet scheme of Monaghan (1989) as used in DualSPHysics, dissertation Eq. 4-5/4-6:
//   v^{n+1} = v^{n-1} + 2 dt a^n,  x^{n+1} = x^n + dt xdot^n + dt^2/2 a^n,  rho^{n+1} = rho^{n-1} + 2 dt D^n,
// and every `reset` steps an Euler step (v^{n+1} = v^n + dt a^n, rho^{n+1} = rho^n + dt D^n) that
// re-couples the two leapfrog sequences (the dissertation's "stop divergence" step; Eq. 4-6 prints
// 0.5 dt F without the square). One rate evaluation per step. velocity0/density0 hold step n-1.
// The leapfrog update is unstable for a diffusion term (Richardson's scheme): with the laminar
// viscosity at its explicit limit the run blew up within 300 steps even with an Euler step every
// 5 steps. So on the leapfrog steps the viscous and SPS terms are evaluated at v^{n-1} (lagged
// diffusion, as leapfrog ocean models do): a forward-Euler step of 2 dt for the dissipative part,
// stable under half the usual viscous time-step limit (time_step.hpp).
#pragma once
#include <algorithm>
#include <cstdint>

#include "fluid/model.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"
#include "fluid/shifting_lind_2012.hpp"

namespace hemosph::fluid::integrators {

template <int D>
void verlet_step(ParticleSet<D>& p, const Model<D>& m, double dt, bool euler) {
  const bool continuity = m.density == DensityModel::continuity;
  const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    const Vec<D> v_n = p.velocity[i];
    const double rho_n = p.density[i];
    if (p.is_fluid(i)) {
      p.position[i] += dt * p.motion(i) + (0.5 * dt * dt) * p.acceleration[i];
      if (m.shifting)
        p.position[i] += lind_2012_shift<D>(p.concentration_gradient[i], p.position_divergence[i], v_n.norm(), m.h, dt,
                                            m.shifting_A, m.shifting_free_surface);
      p.velocity[i] =
          euler ? Vec<D>(v_n + dt * p.acceleration[i]) : Vec<D>(p.velocity0[i] + 2.0 * dt * p.acceleration[i]);
    } else if (p.position_rate.active()) {
      p.position[i] += dt * p.position_rate[i];
    }
    if (continuity) {
      double rho = euler ? rho_n + dt * p.density_rate[i] : p.density0[i] + 2.0 * dt * p.density_rate[i];
      if (!p.is_fluid(i) && m.clamp_boundary_density) rho = std::max(rho, m.rho0 - m.boundary_density_slack);
      p.density[i] = rho;
    }
    // A solute diffuses: forward Euler every step (leapfrog is unstable for diffusion, see above).
    if (m.solute) p.solute[i] += dt * p.solute_rate[i];
    p.velocity0[i] = v_n;
    p.density0[i] = rho_n;
  }
}

}  // namespace hemosph::fluid::integrators
