// SPDX-License-Identifier: MIT
// Volume conservation of the cell (the cytoplasm is incompressible and the membrane's water
// permeability is negligible on the times simulated): U = kv (V - V0)^2 / (2 V0), Fedosov,
// Caswell & Karniadakis (2010) Biophys. J. 98:2215, Eq. (5). kv in nN/um^2 (a pressure, Pa): the
// penalty acts as a uniform pressure kv (V0 - V)/V0 on the membrane.
#pragma once
#include <array>
#include <vector>

#include "bodies/cells/membrane_mesh.hpp"
#include "bodies/cells/membrane_term.hpp"

namespace hemosph::bodies {

class VolumeConservation final : public MembraneTerm {
 public:
  VolumeConservation(const MembraneMesh& rest, double modulus);
  std::string name() const override { return "volume_conservation"; }
  double add_forces(const Positions& x, Positions& f, bool want_energy = true) const override;
  double volume(const Positions& x) const;
  double rest_volume() const { return v0_; }

 private:
  std::vector<std::array<int, 3>> triangles_;
  double v0_ = 0.0, kv_;
};

}  // namespace hemosph::bodies
