// SPDX-License-Identifier: MIT
// The sound speed c0 (fluid.sound_speed, or automatic: Eq. 3-19, c0 = 10 max(U, sqrt(2 g H)),
// raised where a stenosis's pressure or the viscous step call for more) and the equation of state.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "app/scene/draft.hpp"
#include "app/validation/lubrication.hpp"
#include "fluid/time_step.hpp"

namespace hemosph::app::scene {
namespace {

// Darcy's drop mu U L_m / K across a porous matrix of length L_m along the open axis at the
// superficial speed U, with the geometry's first estimate of K (Kozeny-Carman, or the target the
// matrix was calibrated to), or across a continuum porous_medium (its K, over its region's length
// between the planes); 0 without either.
template <int D>
double matrix_drop(const CaseReader& r, const Draft<D>& d, double U) {
  const Geometry<D>& g = d.geometry;
  const int a = d.model.open_boundary->axis;
  const double mu = d.nu * d.model.rho0;
  if (r.has("porous_medium")) {
    double length = d.model.open_boundary->outlet - d.model.open_boundary->inlet;
    if (r.has("porous_medium.region"))
      length = std::min(length, r.vector("porous_medium.region.max")[static_cast<std::size_t>(a)] -
                                    r.vector("porous_medium.region.min")[static_cast<std::size_t>(a)]);
    return mu * U * std::max(length, 0.0) / r.quantity("porous_medium.permeability");
  }
  if (g.matrix_grains == 0 || !(g.matrix_permeability_estimate > 0.0)) return 0.0;
  return mu * U * (g.matrix_hi[a] - g.matrix_lo[a]) / g.matrix_permeability_estimate;
}

// The pressure difference that drives an open channel or vessel at the peak inlet speed U: the
// viscous drop 12 mu U L / H^2 (plane Poiseuille flow of mean U through a gap H over the length L),
// in a vessel the flow rate times the resistance of the stenosed segment (lubrication with its
// wall-slope terms, lubrication.hpp), plus with an oscillating inflow rho |dU/dt|max L, the
// pressure that accelerates the column.
// oscillating_only: the part that swings with the oscillating inflow (the steady part's pressure
// stays above the outlet's).
template <int D>
double open_pressure_scale(const CaseReader& r, const Draft<D>& d, bool oscillating_only = false) {
  const fluid::Model<D>& m = d.model;
  const auto& ob = *m.open_boundary;
  const double U = (oscillating_only ? 0.0 : ob.mean_speed) + ob.oscillation_peak(), L = ob.outlet - ob.inlet,
               mu = d.nu * m.rho0;
  const double gap = std::isfinite(d.geometry.gap) ? d.geometry.gap : L;
  double drop = 12.0 * mu * U * L / (gap * gap);
  if (const auto& v = d.geometry.vessel) {
    const double area = D == 3 ? std::numbers::pi * v->radius * v->radius : 2.0 * v->radius;
    drop = U * area * lubrication::period_resistance_terms(*v, mu, D == 3).total();
  }
  return drop + matrix_drop(r, d, U) + m.rho0 * ob.oscillation_rate() * L;
}

// The highest harmonic n of an oscillating inflow with at least 5 % of the largest one's amplitude.
template <int D>
std::size_t highest_harmonic(const fluid::OpenBoundary<D>& ob) {
  double largest = 0.0;
  for (const auto& c : ob.harmonics) largest = std::max(largest, std::abs(c));
  std::size_t n_top = 1;
  for (std::size_t n = 1; n <= ob.harmonics.size(); ++n)
    if (std::abs(ob.harmonics[n - 1]) >= 0.05 * largest) n_top = n;
  return n_top;
}

// The column between open ends is a compliant one: its pressure, rising with the inflow, stores
// mass at the compliance C = V / (rho0 c0^2), so that the flow leaves through the resistance
// R = drop / Q with the lag tau = R C = (drop / U) L / (rho0 c0^2) behind the inflow (a periodic
// segment stores none). The outflow of the highest harmonic n then lags by n omega tau (the mean
// flow along the vessel, with the compliance spread along it, by a third of that). Returns
// n omega tau at c0 = 1 m/s (it falls as 1 / c0^2); 0 without an oscillating inflow or viscosity.
template <int D>
double compliance_lag_at_unit_sound_speed(const CaseReader& r, const Draft<D>& d) {
  const fluid::Model<D>& m = d.model;
  const auto& ob = m.open_boundary;
  if (!ob || ob->harmonics.empty() || !(d.nu > 0.0)) return 0.0;
  const double U = ob->mean_speed + ob->oscillation_peak(), L = ob->outlet - ob->inlet;
  if (!(U > 0.0)) return 0.0;
  const double resistance = (open_pressure_scale(r, d) - m.rho0 * ob->oscillation_rate() * L) / U;
  return static_cast<double>(highest_harmonic(*ob)) * ob->omega() * resistance * L / m.rho0;
}

// The open column under an oscillating inflow: its acoustic rule (40 L n / T) and its compliance
// rule (n omega tau <= 0.01), raising c0 (and saying why in `how`) where either asks for more.
template <int D>
void raise_for_oscillating_inflow(const CaseReader& r, const Draft<D>& d, double& c0, std::string& how) {
  const fluid::Model<D>& m = d.model;
  // An oscillating inflow moves the whole column between the planes: the column follows it as an
  // incompressible one only when its quarter-wave period 4 L / c0 is short against the forcing's T
  // (at most T/10: c0 >= 40 L / T). The open Womersley channel at c0 = 0.03 m/s (4 L / c0 = 0.7 T,
  // near the quarter-wave resonance) carried a fifth of the flow with a 64 deg phase error; at
  // 40 L / T it meets Womersley's solution (docs/open_boundaries.md). A tabulated waveform holds
  // every harmonic n of at least 5 % of the largest one's amplitude to the same rule, T/n for T: at
  // 40 L / T a four-harmonic heartbeat in the alpha = 3 channel came out with its fundamental's
  // gradient 9.9 % and 13.5 deg off Womersley's (the fourth harmonic's column velocity 18 % high),
  // at 40 L 4 / T 3.8 % and 2.0 deg.
  const auto& ob = m.open_boundary;
  if (!ob || ob->harmonics.empty()) return;
  const std::size_t n_top = highest_harmonic(*ob);
  const double L = ob->outlet - ob->inlet;
  const double c_wave = 40.0 * L * static_cast<double>(n_top) / ob->period;
  if (c_wave > c0) {
    c0 = c_wave;
    how = n_top == 1 ? "raised to 40 L / T, so that the column between the planes follows the oscillating inflow "
                       "(quarter-wave period 4 L / c0 = T/10)"
                     : fmt::format(
                           "raised to 40 L n / T with n = {}, the highest harmonic of the inflow with at least "
                           "5 % of the largest one's amplitude, so that the column between the planes "
                           "follows it (quarter-wave period 4 L / c0 = T / (10 n))",
                           n_top);
  }
  // The compliance's lag (compliance_lag_at_unit_sound_speed) at most 0.01 rad:
  // c0^2 >= n omega (drop / U) L / (0.01 rho0). Measured: the open 75 % stenosis's heartbeat
  // compressed 90 times at the 1 % density rule's c0 = 2 m/s (tau = 0.47 ms, omega tau = 0.33)
  // carried its mean flow 6.7 deg behind the inflow (omega tau / 3 = 6.3 deg) and 3.4 % short of its
  // swing (docs/open_boundaries.md). Uncompressed 0.8 s pulses in the study's vessels lie under it.
  const double c_store = std::sqrt(compliance_lag_at_unit_sound_speed(r, d) / 0.01);
  if (c_store > c0) {
    c0 = c_store;
    const double U = ob->mean_speed + ob->oscillation_peak();
    how = fmt::format(
        "raised so that the open column's compliance lags its outflow behind the inflow's {} by 1 % "
        "(n omega tau = 0.01 with tau = (drop / U) L / (rho0 c0^2), drop {:.3g} Pa at U = {:.3g} m/s)",
        n_top == 1 ? std::string("pulse") : fmt::format("harmonic {}", n_top),
        open_pressure_scale(r, d) - m.rho0 * ob->oscillation_rate() * L, U);
  }
}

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
  // An open channel or vessel is driven by its pressure drop (open_pressure_scale): it must not
  // compress the fluid by more than 1 % either.
  if (const auto& ob = m.open_boundary; ob && nu > 0.0) {
    const double dp_drop = open_pressure_scale(r, d);
    const double c_pressure = std::sqrt(dp_drop / (0.01 * m.rho0));
    if (c_pressure > c0) {
      c0 = c_pressure;
      how = fmt::format(
          "raised so that the open channel's or vessel's viscous pressure drop {:.3g} Pa changes the density by 1 %",
          dp_drop);
    }
  }
  raise_for_oscillating_inflow(r, d, c0, how);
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

// A given sound speed picks nothing silently: what it costs the open column's outflow, where the
// compliance's lag exceeds the automatic rule's 0.01 rad.
template <int D>
void note_compliance_lag(const CaseReader& r, const Draft<D>& d, Scene<D>& S) {
  const double c0 = d.model.c0, lag = compliance_lag_at_unit_sound_speed(r, d) / (c0 * c0);
  if (lag <= 0.01) return;
  S.notes.push_back(fmt::format(
      "fluid.sound_speed = {:.4g} m/s: the open column's compliance lags the outflow {:.3g} rad ({:.2g} deg) behind "
      "the oscillating inflow, the mean flow along the vessel a third of that (the automatic sound speed holds "
      "it to 0.01 rad: {:.4g} m/s; docs/open_boundaries.md)",
      c0, lag, lag * 180.0 / std::numbers::pi, c0 * std::sqrt(lag / 0.01)));
}

}  // namespace

template <int D>
void choose_sound_speed(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  fluid::Model<D>& m = d.model;
  if (auto c = r.optional_quantity("fluid.sound_speed")) {
    m.c0 = *c;
    note_compliance_lag(r, d, S);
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
    // Walls floored at rho0 push back fluid that the flow puts below the rest pressure (near an
    // inlet in backflow, below a negative outlet pressure): an oscillating inflow between walls
    // followed in its forward half and reached a third of it in its backward half. The floor lies
    // lower by twice the pressure that swings with the inflow, plus the outlet's depression; walls
    // still cannot hold more tension than that (unfloored, a fluid particle went through the wall at
    // the inlet of the pulsatile example; lowered by the steady drop too, the open Poiseuille
    // profile's error doubled).
    if (const Geometry<D>& g = d.geometry; g.matrix_grains > 0 && d.nu > 0.0) {
      // The matrix between the planes is a column of compressible fluid behind a Darcy resistance:
      // its pressure diffuses with D_p = rho0 c0^2 K / (mu eps); with the flux given at the inlet and
      // the pressure at the outlet the slowest mode is the quarter wave, settling over 4 L^2 / (pi^2 D_p)
      // (measured on darcy_injection_2d's quick variant: 4 ms, this estimate 4.1 ms).
      const int a = m.open_boundary->axis;
      const double L = m.open_boundary->outlet - m.open_boundary->inlet, K = g.matrix_permeability_estimate;
      const double eps = r.quantity("porous_matrix.porosity");
      const double settle = 4.0 * L * L * d.nu * eps / (std::numbers::pi * std::numbers::pi * m.c0 * m.c0 * K);
      S.notes.push_back(fmt::format(
          "porous matrix between open ends: Darcy drop {:.3g} Pa at the peak inflow (K ~ {:.3g} m^2 over {:.3g} m); "
          "its pressure settles over ~ 4 mu eps L^2 / (pi^2 K rho0 c0^2) = {:.3g} s (run several of these; a "
          "faster sound settles it sooner)",
          matrix_drop(r, d, m.open_boundary->mean_speed + m.open_boundary->oscillation_peak()), K,
          g.matrix_hi[a] - g.matrix_lo[a], settle));
    }
    if (r.has("porous_medium") && d.nu > 0.0) {
      // The continuum's column: every particle is fluid (no grains take volume), so its pressure
      // diffuses with D_p = rho0 c0^2 K / mu and settles over 4 L^2 / (pi^2 D_p), as the matrix's.
      const double L = m.open_boundary->outlet - m.open_boundary->inlet, K = r.quantity("porous_medium.permeability");
      const double settle = 4.0 * L * L * d.nu / (std::numbers::pi * std::numbers::pi * m.c0 * m.c0 * K);
      S.notes.push_back(fmt::format(
          "porous medium between open ends: Darcy drop {:.3g} Pa at the peak inflow (K = {:.3g} m^2); its pressure "
          "settles over ~ 4 mu L^2 / (pi^2 K rho0 c0^2) = {:.3g} s (run several of these)",
          matrix_drop(r, d, m.open_boundary->mean_speed + m.open_boundary->oscillation_peak()), K, settle));
      // Density diffusion carries a mass flux delta h c0 |grad rho| down the Darcy gradient
      // (|grad rho| = mu U / (K c0^2)): the flow through the medium comes out short by about
      // delta h nu / (K c0) of U. Measured on a 2D continuum column (K = 7.98e-11 m^2, c0 = 4 m/s):
      // 2.2 % at h = 40 um, 1.1 % at 20 um (estimate 1.25 %, 0.63 %); 0.002 % without it.
      if (r.choice("methods.density_diffusion") != "none") {
        const double short_by = r.quantity("methods.delta") * m.h * d.nu / (K * m.c0);
        S.notes.push_back(fmt::format(
            "porous medium between open ends with density diffusion: its mass flux down the Darcy gradient leaves "
            "the flow through the medium short by ~ delta h nu / (K c0) = {:.2g} (measured ~1.8x this estimate); "
            "methods.density_diffusion: none removes it (the Darcy drag damps the acoustic noise it is for)",
            short_by));
      }
    }
    if (d.nu > 0.0)
      m.boundary_density_slack = 2.0 * (open_pressure_scale(r, d, true) + std::max(0.0, -gauge)) / (m.c0 * m.c0);
  }
  if (r.choice("fluid.eos") == "tait")
    m.eos = fluid::eos::Tait{m.rho0, m.c0, gamma, d.background};
  else
    m.eos = fluid::eos::Linear{m.rho0, m.c0, d.background};
}

template void choose_sound_speed<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void choose_sound_speed<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene
