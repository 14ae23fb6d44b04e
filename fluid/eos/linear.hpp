// SPDX-License-Identifier: MIT
// Linear equation of state of Morris, Fox & Zhu (1997), dissertation Eq. 3-17, written relative to
// the rest density: p = c0^2 (rho - rho0) + p_b. Morris's p = c^2 rho is this with p_b = c0^2 rho0.
// Eq. 3-18 shows it is the first-order expansion of the Tait form.
#pragma once

namespace hemosph::fluid::eos {

struct Linear {
  static constexpr const char* name = "linear";
  double rho0 = 1000.0, c0 = 10.0, background = 0.0;

  double pressure(double rho) const { return c0 * c0 * (rho - rho0) + background; }
  double density(double p) const { return rho0 + (p - background) / (c0 * c0); }
  double sound_speed(double) const { return c0; }
};

}  // namespace hemosph::fluid::eos
