// SPDX-License-Identifier: MIT
// Bending of the membrane: one dihedral term per mesh edge, U = kb [1 - cos(theta - theta0)]
// (Kantor & Nelson 1987, Phys. Rev. A 36:4020; as used by Fedosov et al. 2010 Biophys. J. 98:2215,
// Eq. 4). For a triangulated sphere the Helfrich modulus is kappa = sqrt(3) kb / 2, so
// kb = 2 kappa / sqrt(3). theta0 of each hinge is its angle in the resting cell: the biconcave
// reference shape carries no bending stress. The gradient of the dihedral angle is the standard
// four-point formula (Blondel & Karplus 1996, J. Comput. Chem. 17:1132).
#pragma once
#include <array>
#include <vector>

#include "bodies/cells/membrane_mesh.hpp"
#include "bodies/cells/membrane_term.hpp"

namespace hemosph::bodies {

class DihedralBending final : public MembraneTerm {
 public:
  // bending_modulus kappa in nN um (1e-15 J).
  DihedralBending(const MembraneMesh& rest, double bending_modulus);
  std::string name() const override { return "dihedral_bending"; }
  double add_forces(const Positions& x, Positions& f, bool want_energy = true) const override;
  // Signed dihedral angle a-b-c-d of a hinge.
  static double angle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                      const Eigen::Vector3d& d);

 private:
  std::vector<std::array<int, 4>> hinges_;
  std::vector<double> cos0_, sin0_;  // of the rest angles
  double kb_;
};

}  // namespace hemosph::bodies
