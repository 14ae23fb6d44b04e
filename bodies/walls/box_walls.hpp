// SPDX-License-Identifier: MIT
// Plane walls on the faces of an axis-aligned box, made of dynamic boundary particles (dissertation
// section 4.5.2; Crespo et al. 2007): layers of particles on the fluid's lattice behind each wall
// face, deep enough to cover the kernel support. Every particle records the unit normal of the wall
// surface (into the fluid) and its distance behind it, for no-slip extrapolation (Morris et al. 1997);
// particles in an edge or corner where two walls meet point along the diagonal to the nearest
// point of the box. A corner particle belongs to the first listed wall among the faces it lies behind.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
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
struct BoxWall {
  std::string name;
  int axis = 0;        // face normal axis
  bool upper = false;  // the x_max (true) or x_min (false) face
  Vector<D> velocity = Vector<D>::Zero();
  std::vector<WallParticle<D>> particles;
};

// The lattice is lo + (k + 1/2) dp; `walls` names the faces (axis, upper) in priority order.
template <int D>
void fill_box_walls(std::vector<BoxWall<D>>& walls, const Vector<D>& lo, const Vector<D>& hi,
                    const std::array<bool, D>& periodic, double dp, int layers) {
  std::array<long, D> n{}, k0{}, k1{};
  for (int a = 0; a < D; ++a) {
    n[a] = static_cast<long>(std::lround((hi[a] - lo[a]) / dp));
    k0[a] = periodic[a] ? 0 : -layers;
    k1[a] = periodic[a] ? n[a] : n[a] + layers;
  }
  auto wall_of_face = [&](int axis, bool upper) -> int {
    for (std::size_t w = 0; w < walls.size(); ++w)
      if (walls[w].axis == axis && walls[w].upper == upper) return static_cast<int>(w);
    return -1;
  };
  std::array<long, D> k = k0;
  for (;;) {
    bool outside = false, all_walled = true;
    int owner = -1;
    Vector<D> x, nearest;
    for (int a = 0; a < D; ++a) {
      x[a] = lo[a] + (static_cast<double>(k[a]) + 0.5) * dp;
      nearest[a] = std::min(std::max(x[a], lo[a]), hi[a]);
      if (k[a] < 0 || k[a] >= n[a]) {
        outside = true;
        const int w = wall_of_face(a, k[a] >= n[a]);
        if (w < 0) all_walled = false;
        else if (owner < 0 || w < owner) owner = w;
      }
    }
    if (outside && all_walled) {
      const Vector<D> behind = x - nearest;
      const double depth = behind.norm();
      walls[static_cast<std::size_t>(owner)].particles.push_back({x, -behind / depth, depth});
    }
    int a = 0;
    for (; a < D; ++a) {
      if (++k[a] < k1[a]) break;
      k[a] = k0[a];
    }
    if (a == D) break;
  }
}

}  // namespace hemosph::bodies
