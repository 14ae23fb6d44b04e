// SPDX-License-Identifier: MIT
// The sound speed c0 (fluid.sound_speed, or automatic: Eq. 3-19, c0 = 10 max(U, sqrt(2 g H)),
// raised where a stenosis's pressure or the viscous step call for more) and the equation of state.
#include <fmt/format.h>

#include <cmath>

#include "app/scene/draft.hpp"
#include "app/validation/lubrication.hpp"
#include "fluid/time_step.hpp"

namespace hemosph::app::scene {
namespace {

template <int D>
double automatic_sound_speed(const CaseReader& r, const Draft<D>& d, const FlowScales& sc, std::string& how) {
  const fluid::Model<D>& m = d.model;
  const double g = m.gravity.norm(), f = m.body_force.peak_magnitude(), nu = d.nu;
  const double scale = std::max(sc.velocity, std::sqrt(2.0 * g * sc.depth));
  if (!(scale > 0.0))
    r.fail("fluid.sound_speed",
           "cannot be chosen automatically: nothing drives a flow (no body force, gravity, "
           "moving wall or initial velocity); give fluid.sound_speed");
  double c0 = 10.0 * scale;
  how = "10 max(U, sqrt(2 g H)), Eq. 3-19";
  // The pressure a body force builds through a stenosis must not compress the fluid by more than
  // 1 % either: c0^2 >= dp / (0.01 rho0), the pressure term of Morris et al. (1997, sec. 2.2),
  // with dp the range of the lubrication pressure at peak forcing.
  if (d.geometry.vessel && nu > 0.0 && f > 0.0) {
    const double dp_range = lubrication::pressure_range(*d.geometry.vessel, nu * m.rho0, D == 3, m.rho0 * f);
    const double c_pressure = std::sqrt(dp_range / (0.01 * m.rho0));
    if (c_pressure > c0) {
      c0 = c_pressure;
      how = fmt::format(
          "raised from 10 max(U, sqrt(2 g H)) so that the lubrication pressure range {:.3g} Pa "
          "changes the density by 1 %",
          dp_range);
    }
  }
  // An open channel is driven by its pressure drop, 12 mu U L / H^2 at the peak inlet speed (plane
  // Poiseuille flow of mean U through a gap H over the length L): it must not compress the fluid by
  // more than 1 % either.
  if (const auto& ob = m.open_boundary; ob && nu > 0.0) {
    const double U = ob->mean_speed + std::abs(ob->amplitude), L = ob->outlet - ob->inlet;
    const double gap = std::isfinite(d.geometry.gap) ? d.geometry.gap : L;
    const double dp_drop = 12.0 * nu * m.rho0 * U * L / (gap * gap);
    const double c_pressure = std::sqrt(dp_drop / (0.01 * m.rho0));
    if (c_pressure > c0) {
      c0 = c_pressure;
      how = fmt::format("raised so that the open channel's viscous pressure drop {:.3g} Pa changes the density by 1 %",
                        dp_drop);
    }
  }
  // Where the explicit viscous limit sets the step anyway, a faster sound costs nothing and lets
  // the pressure settle sooner (one crossing of the domain takes L/c0) with smaller density
  // errors: raise c0 to where the acoustic limit meets the viscous one.
  if (m.viscosity != fluid::ViscosityModel::artificial && nu > 0.0 && !r.boolean("methods.implicit_viscosity")) {
    const double c_free = r.quantity("time.cfl_acoustic") * nu * fluid::viscous_stiffness(m.viscosity, D) /
                          (r.quantity("time.cfl_viscous") * m.h);
    if (c_free > c0) {
      c0 = c_free;
      how = "raised from 10 max(U, sqrt(2 g H)) to where the acoustic step equals the viscous one";
    }
  }
  return c0;
}

}  // namespace

template <int D>
void choose_sound_speed(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  fluid::Model<D>& m = d.model;
  if (auto c = r.optional_quantity("fluid.sound_speed")) {
    m.c0 = *c;
  } else {
    std::string how;
    m.c0 = automatic_sound_speed(r, d, S.scales, how);
    S.notes.push_back(fmt::format("fluid.sound_speed = {:.4g} m/s (automatic: {})", m.c0, how));
  }
  const double gamma = r.quantity("fluid.gamma");
  d.background = r.quantity("fluid.background_pressure");
  if (m.open_boundary) {
    // The fluid starts at rest at the background pressure; an outlet held far from it would
    // compress the fluid by more than the 1 % the sound speed is chosen for (Eq. 3-19).
    const double gauge = m.open_boundary->outlet_pressure, limit = 0.01 * m.rho0 * m.c0 * m.c0;
    if (std::abs(gauge) > limit)
      r.fail("open_boundaries.outlet.pressure",
             fmt::format("{:.4g} Pa relative to the background changes the density by {:.3g} % at the sound speed "
                         "{:.4g} m/s (at most 1 %: |p| <= 0.01 rho0 c0^2 = {:.4g} Pa). It is a gauge pressure: "
                         "an absolute outlet pressure (e.g. 30 mmHg) is the reference of the reported pressures, "
                         "not a pressure the weakly compressible fluid is held at",
                         gauge, 100.0 * gauge / (m.rho0 * m.c0 * m.c0), m.c0, limit));
    m.open_boundary->outlet_pressure += d.background;  // as the pressure field reads it
  }
  if (r.choice("fluid.eos") == "tait")
    m.eos = fluid::eos::Tait{m.rho0, m.c0, gamma, d.background};
  else
    m.eos = fluid::eos::Linear{m.rho0, m.c0, d.background};
}

template void choose_sound_speed<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void choose_sound_speed<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene
