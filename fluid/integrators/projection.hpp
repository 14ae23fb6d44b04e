// SPDX-License-Identifier: MIT
// The particle updates of one incompressible SPH step by projection (Cummins & Rudman 1999; in the
// form of Xu, Stansby & Laurence 2009 and Lind et al. 2012, with the positions advanced by the mean
// of the old and the projected velocity):
//   predict  v* = v^n + dt a^n    (a^n: every force at x^n, the pressure p^n included; the driving
//                                  force at t + dt/2)
//            [implicit viscosity by Crank-Nicolson: (M + dt/2 L) v** = M (v* - dt/2 L v^n) + wall
//             terms, one operator assembled at x^n (viscosity/implicit_morris_1997.hpp)]
//   project  v^{n+1} = v* - dt grad(dp)/rho, p^{n+1} = p^n + dp   (pressure/ppe_cummins_rudman_1999.hpp)
//   correct  x^{n+1} = x^n + dt (v^n + v^{n+1}) / 2 + the shift of Lind et al. (2012), Eq. 4-9..4-17
//            (tangential to an immersed membrane next to one: ParticleSet::membrane_normal)
// The projection is incremental (Goda 1979; van Kan 1986): the pressure is the last step's plus the
// increment, which also corrects what the last, approximate, projection left of the divergence
// (the whole pressure each step let fluid creep into the walls: see the pressure equation's
// header). The checkpoint keeps the pressure. The density stays rho0 (its error is reported
// from the kernel sum); walls move by their position_rate and keep their prescribed velocity.
#pragma once
#include <cstdint>

#include "fluid/model.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"
#include "fluid/shifting_lind_2012.hpp"

namespace hemosph::fluid::integrators {

// The driving force of the rates (at t) is taken at the step's midpoint instead, t + dt/2, so that
// a pulsatile forcing is integrated to second order (the midpoint rule; at t it lagged the
// Womersley phase by dt/2).
template <int D>
void projection_predict(ParticleSet<D>& p, const Model<D>& m, double t, double dt) {
  const Vec<D> drive_change = m.body_force.at(t + 0.5 * dt) - m.body_force.at(t);
  const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    p.position0[i] = p.position[i];
    p.velocity0[i] = p.velocity[i];
    if (!p.is_fluid(i)) continue;
    if (m.body_force.applies(p.position[i])) p.acceleration[i] += drive_change;
    p.velocity[i] += dt * p.acceleration[i];
  }
}

// implicit_viscosity: viscous_acceleration holds the solve's viscous acceleration (fluid) or the
// viscous reaction (walls), added to the acceleration each reports.
template <int D>
void projection_correct(ParticleSet<D>& p, const Model<D>& m, double dt, bool implicit_viscosity) {
  const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (implicit_viscosity) p.acceleration[i] += p.viscous_acceleration[i];
    if (p.is_fluid(i)) {
      p.position[i] = p.position0[i] + (0.5 * dt) * (p.velocity0[i] + p.velocity[i]);
      if (m.shifting) {
        Vec<D> shift = lind_2012_shift<D>(p.concentration_gradient[i], p.position_divergence[i], p.velocity[i].norm(),
                                          m.h, dt, m.shifting_A, m.shifting_free_surface);
        if (p.membrane_normal.active()) shift -= shift.dot(p.membrane_normal[i]) * p.membrane_normal[i];
        p.position[i] += shift;
      }
    } else if (p.position_rate.active()) {
      p.position[i] = p.position0[i] + dt * p.position_rate[i];
    }
    if (m.solute) p.solute[i] += dt * p.solute_rate[i];
  }
}

}  // namespace hemosph::fluid::integrators
