// SPDX-License-Identifier: MIT
// The scales of the flow, estimated before running: the velocity U (from the walls, the initial
// velocity or the steady response to the driving force), the length L of the Reynolds number and
// the depth H under gravity. They set the automatic sound speed (Eq. 3-19) and the dimensionless
// numbers of `hemosph check`, and bound the inertia scaling (fluid.inertia_scale).
#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "app/case/vectors.hpp"
#include "app/scene/draft.hpp"
#include "app/scene/initial_conditions.hpp"

namespace hemosph::app::scene {
namespace {

// The peak speed the driving force gives, and how it was estimated.
template <int D>
std::pair<double, std::string> driven_speed(const Draft<D>& d, double f, double length) {
  const fluid::Model<D>& m = d.model;
  const Geometry<D>& geo = d.geometry;
  const auto u_steady = geo.peak_speed(f, d.nu);
  if (!u_steady) return {std::sqrt(f * length), "body force over the fluid extent, sqrt(F L)"};
  double u = *u_steady;
  std::string how = geo.vessel && geo.vessel->s0 > 0.0 ? "body force, peak speed at the throat by lubrication"
                    : geo.conduit == Conduit::pipe     ? "body force in a pipe, F R^2/(4 nu)"
                                                       : "body force in a channel, F L^2/(8 nu)";
  if (m.body_force.periodic()) {
    const double omega = 2.0 * std::numbers::pi / m.body_force.period;
    // (The flow-rate controller's scale multiplies the mean as it does the peak.)
    const double steady = m.body_force.tabulated() ? 0.0 : m.body_force.scale * m.body_force.mean.norm();
    const double u_inertial = *geo.peak_speed(steady, d.nu) + (f - steady) / omega;
    if (u_inertial < u) u = u_inertial, how = "body force, steady part + oscillating part F/omega";
  }
  return {u, how};
}

// fluid.inertia_scale = s lifts the Reynolds number by s: refused beyond fluid.max_scaled_reynolds.
template <int D>
void check_inertia_scale(const CaseReader& r, const Draft<D>& d, Scene<D>& S) {
  const double s_inertia = S.inertia_scale;
  if (s_inertia == 1.0) return;
  const FlowScales& sc = S.scales;
  if (!(d.nu > 0.0)) r.fail("fluid.inertia_scale", "needs a physical viscosity (inertia scaling is for creeping flow)");
  const double re = sc.velocity * sc.length / d.nu, bound = r.quantity("fluid.max_scaled_reynolds");
  if (re > bound)
    r.fail(
        "fluid.inertia_scale",
        fmt::format("= {:g} lifts the Reynolds number U L / nu to {:.3g} (physical {:.3g}; U = {:.3g} m/s from the {}, "
                    "L = {:.3g} m), above fluid.max_scaled_reynolds = {:g}: the flow would no longer be creeping; "
                    "the largest factor allowed is {:.4g}",
                    s_inertia, re, re / s_inertia, sc.velocity, sc.velocity_source, sc.length, bound,
                    bound / (re / s_inertia)));
  S.notes.push_back(
      fmt::format("inertia scaling {:g}: density {:.4g} kg/m^3, driving accelerations / {:g}; Reynolds "
                  "{:.3g} (physical {:.3g})",
                  s_inertia, d.model.rho0, s_inertia, re, re / s_inertia));
}

}  // namespace

template <int D>
void estimate_scales(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  const fluid::Model<D>& m = d.model;
  const Geometry<D>& geo = d.geometry;
  FlowScales& sc = S.scales;
  sc.kinematic_viscosity = d.nu;
  const double g = m.gravity.norm();
  if (g > 0.0) {
    const auto [bottom, top] = extent_along<D>(geo.region_lo, geo.region_hi, -m.gravity / g);
    sc.depth = top - bottom;
  }
  sc.length = std::isfinite(geo.gap) ? geo.gap : (sc.depth > 0 ? sc.depth : (geo.region_hi - geo.region_lo).minCoeff());
  auto consider = [&](double u, std::string how) {
    if (u > sc.velocity) sc.velocity = u, sc.velocity_source = std::move(how);
  };
  for (const auto& w : geo.walls) consider(w.velocity.norm(), "wall speed of " + w.name);
  consider(to_vec<D>(r.vector("fluid.initial_velocity")).norm(), "initial velocity");
  if (const auto& ob = m.open_boundary) {
    double peak = (ob->mean_speed + ob->oscillation_peak()) *
                  (ob->profile == fluid::InletProfile::parabolic ? (ob->tube ? 2.0 : 1.5) : 1.0);
    std::string how = "open_boundaries.inlet (peak speed)";
    if (geo.vessel && geo.vessel->s0 > 0.0) {  // the same flow through the throat
      const double narrowing = geo.vessel->radius / geo.vessel->throat_radius();
      peak *= D == 3 ? narrowing * narrowing : narrowing;
      how = "open_boundaries.inlet, peak speed at the throat";
    }
    consider(peak, how);
  }
  consider(InitialConditions<D>(r).peak_speed(geo.region_lo, geo.region_hi), "initial_conditions.velocity");
  if (const double f = m.body_force.peak_magnitude(); f > 0.0) {
    auto [u, how] = driven_speed(d, f, sc.length);
    consider(u, std::move(how));
  }
  check_inertia_scale(r, d, S);
}

template void estimate_scales<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void estimate_scales<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene
