// SPDX-License-Identifier: MIT
// One conservative term of the membrane energy (springs, bending, area, volume): from the node
// positions it adds -dU/dx to the forces and returns U. Every term is a function of the positions
// only and invariant under rigid motion, so its forces sum to zero net force and torque (tested).
// Units: um, nN, nN um (membrane_units.hpp).
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hemosph::bodies {

using Positions = std::vector<Eigen::Vector3d>;

class MembraneTerm {
 public:
  virtual ~MembraneTerm() = default;
  virtual std::string name() const = 0;
  // Adds this term's forces to f (same size as x) and returns its energy (0 unless want_energy:
  // the time step needs only the forces).
  virtual double add_forces(const Positions& x, Positions& f, bool want_energy = true) const = 0;
};

}  // namespace hemosph::bodies
