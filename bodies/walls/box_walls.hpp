// SPDX-License-Identifier: MIT
// Plane walls on the faces of an axis-aligned box: layers of boundary particles on the fluid's
// lattice behind each wall face. Particles in an edge or corner where two walls meet point along the
// diagonal to the nearest point of the box; a corner particle belongs to the first listed wall among
// the faces it lies behind.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "bodies/walls/wall.hpp"

namespace hemosph::bodies {

struct BoxFace {
  int axis = 0;        // face normal axis
  bool upper = false;  // the x_max (true) or x_min (false) face
};

// The lattice is lo + (k + 1/2) dp; faces[w] is the face of walls[w], in priority order.
template <int D>
void fill_box_walls(std::vector<Wall<D>>& walls, const std::vector<BoxFace>& faces, const Vector<D>& lo,
                    const Vector<D>& hi, const std::array<bool, D>& periodic, double dp, int layers) {
  std::array<long, D> n{}, k0{}, k1{};
  for (int a = 0; a < D; ++a) {
    n[a] = static_cast<long>(std::lround((hi[a] - lo[a]) / dp));
    k0[a] = periodic[a] ? 0 : -layers;
    k1[a] = periodic[a] ? n[a] : n[a] + layers;
  }
  auto wall_of_face = [&](int axis, bool upper) -> int {
    for (std::size_t w = 0; w < faces.size(); ++w)
      if (faces[w].axis == axis && faces[w].upper == upper) return static_cast<int>(w);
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
        if (w < 0)
          all_walled = false;
        else if (owner < 0 || w < owner)
          owner = w;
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
