// SPDX-License-Identifier: MIT
// A wall of dynamic boundary particles (dissertation section 4.5.2; Crespo et al. 2007): particles
// behind the wall surface, deep enough to cover the kernel support, each with the unit normal of the
// surface (pointing into the fluid) and its depth behind it, which the no-slip extrapolation of
// Morris et al. (1997) and the wall models need. The generators (box faces, vessels) fill these.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hemosph::bodies {

template <int D>
using Vector = Eigen::Matrix<double, D, 1>;

template <int D>
struct WallParticle {
  Vector<D> position;
  Vector<D> normal;  // unit, pointing into the fluid
  double depth;      // distance behind the wall surface
};

template <int D>
struct Wall {
  std::string name;
  // Velocity of the wall surface, tangential: the no-slip condition takes it. Along periodic axes
  // the particles themselves translate with it (an endless plate); otherwise they stay in place and
  // only the surface slides (a lid or a belt whose particles would otherwise leave its extent).
  Vector<D> velocity = Vector<D>::Zero();
  bool particles_move = false;
  std::vector<WallParticle<D>> particles;
};

}  // namespace hemosph::bodies
