// SPDX-License-Identifier: MIT
// In-plane elasticity of the spectrin network: one worm-like-chain + power (WLC-POW) spring per
// mesh edge, Fedosov, Caswell & Karniadakis (2010) Biophys. J. 98:2215, Eqs. (2)-(3):
//   U_WLC = (kBT lm / 4p) (3x^2 - 2x^3) / (1 - x),  x = l / lm,     U_POW = kp / ((m - 1) l^(m-1)).
// The WLC part hardens as x -> 1 (the strain stiffening of the real membrane); the power part
// sets the spring free of force at its rest length l0 (the resting cell is stress free). With
// x0 = l0 / lm and exponent m, the linear shear modulus of a triangular network is
// mu0 = sqrt(3) k / 4 with k = U''(l0) (their Eq. 12); here kBT/p of every spring is set from its
// own l0 so that each spring gives the same k = 4 mu0 / sqrt(3): the modulus is uniform on a mesh
// whose edges are not.
#pragma once
#include <vector>

#include "bodies/cells/membrane_mesh.hpp"
#include "bodies/cells/membrane_term.hpp"

namespace hemosph::bodies {

class WlcPowSpring final : public MembraneTerm {
 public:
  // shear_modulus in nN/um; x0 = l0/lm in (0, 1); exponent m > 1.
  WlcPowSpring(const MembraneMesh& rest, double shear_modulus, double x0, double exponent);
  std::string name() const override { return "wlc_pow_spring"; }
  double add_forces(const Positions& x, Positions& f, bool want_energy = true) const override;
  // Force along the link (positive = pulling the ends together) and stiffness of spring `e` at length l.
  double tension(std::size_t e, double l) const;
  double max_strain(const Positions& x) const;  // max over edges of l / l0 - 1
  const std::vector<std::array<int, 2>>& edges() const { return edges_; }

 private:
  struct Spring {
    double l0, lm, a, kp;  // a = kBT/p (nN), kp (nN um^m)
  };
  std::vector<std::array<int, 2>> edges_;
  std::vector<Spring> springs_;
  double m_;
};

}  // namespace hemosph::bodies
