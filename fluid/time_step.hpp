// SPDX-License-Identifier: MIT
// Adaptive time step, dissertation Eq. 4-1..4-4 plus the viscous limit of Morris et al. (1997):
//   acoustic/CFL  dt_cv = lambda_1 h / (c_max (1 + 0.6 alpha) + max_ij |mu_ij|)   (Eq. 4-2; the
//                 relative-velocity term is always counted, as in Monaghan & Kos 1999, so that
//                 a flow with |u| not << c is still bounded; alpha = 0 without artificial viscosity)
//   force         dt_f  = lambda_2 sqrt(h / max_i |f_i|)                          (Eq. 4-3)
//   viscous       dt_nu = 0.125 h^2 / nu_max          (and 0.125 h^2 / D of a solute; explicit laminar viscosity only,
//   none with
//                 implicit viscosity; half
//                 that with Verlet, whose leapfrog step spans 2 dt)
//   advection     dt_a  = cfl_advection h / |v|max   (incompressible SPH only, which has no acoustic limit)
//   dt = min of the three (Eq. 4-4 with lambda_1 = 0.4, lambda_2 = 0.25 by default; the acoustic and
//   viscous limits are halved for the Verlet scheme, see below).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "fluid/model.hpp"
#include "fluid/viscosity/monaghan_2005_central.hpp"

namespace hemosph::fluid {

struct TimeStepLimits {
  double acoustic = std::numeric_limits<double>::infinity();
  double force = std::numeric_limits<double>::infinity();
  double viscous = std::numeric_limits<double>::infinity();
  double advection = std::numeric_limits<double>::infinity();  // isph: cfl_advection h / |v|max
  double cap = std::numeric_limits<double>::infinity();        // time.max_step

  double min() const { return std::min({acoustic, force, viscous, advection, cap}); }
  std::string dominant() const {
    const double m = min();
    return m == acoustic    ? "acoustic"
           : m == force     ? "force"
           : m == viscous   ? "viscous"
           : m == advection ? "advection"
                            : "max_step";
  }
};

// The largest time-step factors measured stable (tools/stability_map.py, docs/stability.md): the
// symplectic scheme ran at every acoustic factor up to the schema's 1.0 (hydrostatic column) and
// at cfl_viscous 0.5, not 0.6 (start-up Poiseuille, explicit viscosity); Verlet at cfl_acoustic 0.4
// (not 0.6) and cfl_viscous 0.5 (not 0.6), its own halving of both limits included.
struct StableFactors {
  double acoustic, viscous;
};
// The central viscous form (monaghan_2005), on cfl_viscous's scale (its limit divided by 2(D+2)):
// stable to 1.0 in 2D and 0.4 in 3D with the symplectic scheme (docs/stability.md).
inline StableFactors measured_stable_factors(IntegratorKind k, ViscosityModel v = ViscosityModel::morris_1997,
                                             int dimension = 2) {
  StableFactors f = k == IntegratorKind::verlet ? StableFactors{0.4, 0.5} : StableFactors{1.0, 0.5};
  if (v == ViscosityModel::monaghan_2005) f.viscous = dimension == 2 ? 1.0 : 0.4;
  return f;
}

// How much shorter a viscosity model's explicit viscous step is than the Morris form's (1 for Morris).
inline double viscous_stiffness(ViscosityModel v, int dimension) {
  return v == ViscosityModel::monaghan_2005 ? viscosity::central_form_factor(dimension) : 1.0;
}

template <int D>
TimeStepLimits time_step_limits(const Model<D>& m, double c_max, double max_mu, double max_force, double nu_max,
                                double max_speed = 0.0) {
  TimeStepLimits L;
  const double alpha = m.viscosity == ViscosityModel::artificial ? m.artificial_alpha : 0.0;
  // Incompressible SPH has no sound: its step is bounded by how far a particle moves, a fraction
  // of h (Cummins & Rudman 1999; Lind et al. 2012 use 0.1-0.25), by the force and viscous limits.
  if (m.integrator == IntegratorKind::isph) {
    if (max_speed > 0.0) L.advection = m.cfl_advection * m.h / max_speed;
  } else {
    L.acoustic = m.cfl_acoustic * m.h / (c_max * (1.0 + 0.6 * alpha) + max_mu);
  }
  // The two-step leapfrog of Verlet is stable for oscillations up to omega dt = 1, half the range
  // of the symplectic scheme (omega dt = 2): its acoustic step is halved (measured: the hydrostatic
  // column blew up with Verlet at lambda_1 = 0.3 and 0.4, ran at 0.2; symplectic ran at 0.6).
  if (m.integrator == IntegratorKind::verlet) L.acoustic *= 0.5;
  if (max_force > 0.0) L.force = m.cfl_force * std::sqrt(m.h / max_force);
  if (m.viscosity != ViscosityModel::artificial && !m.implicit_viscosity && nu_max > 0.0) {
    L.viscous = m.cfl_viscous * m.h * m.h / nu_max;
    // The central form (monaghan_2005) weighs the longitudinal part of v_ij by 2(D+2) where Morris
    // weighs all of it by 2, and next to a wall the no-slip factor beta multiplies that: measured
    // stable at 0.125 h^2/nu in 2D (unstable at 0.19) and at 0.04 in 3D (unstable at 0.08), where
    // Morris runs to 0.5. Dividing by 2(D+2) keeps cfl_viscous on Morris's scale: the measured
    // stable factors become 1.0 (2D) and 0.4 (3D).
    if (m.viscosity == ViscosityModel::monaghan_2005) L.viscous /= viscous_stiffness(m.viscosity, D);
    // Verlet advances the (lagged) viscous term over 2 dt: half the step for the same stability.
    if (m.integrator == IntegratorKind::verlet) L.viscous *= 0.5;
  }
  // A diffusing solute is explicit whatever the viscosity: the same limit with its diffusivity.
  if (m.solute && m.solute_diffusivity > 0.0)
    L.viscous = std::min(L.viscous, m.cfl_viscous * m.h * m.h / m.solute_diffusivity);
  // Darcy drag, explicit: dt nu_max / K < 2, with a factor 4 of margin (it joins the viscous limit).
  if (m.inverse_permeability > 0.0 && nu_max > 0.0)
    L.viscous = std::min(L.viscous, 0.5 / (nu_max * m.inverse_permeability));
  L.cap = m.max_step;
  return L;
}

}  // namespace hemosph::fluid
