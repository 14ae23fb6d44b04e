// SPDX-License-Identifier: MIT
// Area incompressibility of the lipid bilayer, the global and local penalties of Fedosov,
// Caswell & Karniadakis (2010) Biophys. J. 98:2215, Eq. (5):
//   U = ka (A - A0)^2 / (2 A0) + sum_j kd (A_j - A_j0)^2 / (2 A_j0),
// A the total area, A_j the area of triangle j, 0 = resting cell. ka, kd in nN/um (an area
// modulus, N/m); the membrane's area-expansion modulus is K = 2 mu0 + ka + kd (their Eq. 13).
#pragma once
#include <array>
#include <vector>

#include "bodies/cells/membrane_mesh.hpp"
#include "bodies/cells/membrane_term.hpp"

namespace hemosph::bodies {

class AreaConservation final : public MembraneTerm {
 public:
  AreaConservation(const MembraneMesh& rest, double global_modulus, double local_modulus);
  std::string name() const override { return "area_conservation"; }
  double add_forces(const Positions& x, Positions& f, bool want_energy = true) const override;
  double area(const Positions& x) const;
  double rest_area() const { return a0_; }

 private:
  std::vector<std::array<int, 3>> triangles_;
  std::vector<double> a0j_;
  double a0_ = 0.0, ka_, kd_;
};

}  // namespace hemosph::bodies
