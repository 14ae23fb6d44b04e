// SPDX-License-Identifier: MIT
// The resting red blood cell: the biconcave profile of Evans & Fung (1972), Microvasc. Res.
// 4:335-347, z(r) = +-0.5 sqrt(1 - (r/R0)^2) (c0 + c1 (r/R0)^2 + c2 (r/R0)^4), mean shape at
// 300 mOsm: R0 = 3.91 um, c0 = 0.81 um, c1 = 7.83 um, c2 = -4.39 um (diameter 7.82 um, area
// 134.1 um^2, volume 94.1 um^3; ../shared/validation/rbc_shape_evans_fung1972.csv). The disc lies
// in the x-y plane, its axis along z. Lengths in um.
#pragma once
#include <Eigen/Core>

#include "bodies/cells/membrane_mesh.hpp"

namespace hemosph::bodies {

struct EvansFungShape {
  double radius = 3.91;                     // R0, um
  double c0 = 0.81, c1 = 7.83, c2 = -4.39;  // um

  // Half thickness at distance r from the axis (0 outside the disc).
  double half_thickness(double r) const;
  // F(x) = z^2 - h(r)^2: zero on the surface, negative inside. A polynomial in x, y, z, so its
  // gradient is smooth everywhere, the rim included (where h has a vertical tangent).
  double implicit(const Eigen::Vector3d& x) const;
  Eigen::Vector3d implicit_gradient(const Eigen::Vector3d& x) const;
  // The surface point reached from x by Newton steps along the gradient of F.
  Eigen::Vector3d project(const Eigen::Vector3d& x) const;
};

// A closed triangulated surface of the resting cell: a geodesic sphere of the given frequency f
// (10 f^2 + 2 vertices: f = 5, 7, 10, 14 give 252, 492, 1002, 1962), mapped onto the biconcave
// surface and relaxed tangentially for near-uniform edges. Triangles are oriented outward.
MembraneMesh make_evans_fung_mesh(int frequency, const EvansFungShape& shape = {});
// The frequency whose vertex count is closest to `vertices`.
int geodesic_frequency_for(int vertices);

}  // namespace hemosph::bodies
