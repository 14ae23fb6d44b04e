// SPDX-License-Identifier: MIT
// The box the particles live in, and which of its axes are periodic (dissertation section 4.5.3).
#pragma once
#include <array>
#include <cmath>

#include "fluid/vec.hpp"

namespace hemosph::fluid {

template <int D>
struct Domain {
  Vec<D> lo = Vec<D>::Zero();
  Vec<D> hi = Vec<D>::Ones();
  std::array<bool, D> periodic{};

  Vec<D> length() const { return hi - lo; }

  // Maps a position back into [lo, hi) along the periodic axes.
  void wrap(Vec<D>& x) const {
    for (int a = 0; a < D; ++a) {
      if (!periodic[a]) continue;
      const double L = hi[a] - lo[a];
      if (x[a] < lo[a] || x[a] >= hi[a]) {
        x[a] -= L * std::floor((x[a] - lo[a]) / L);
        if (x[a] >= hi[a]) x[a] = lo[a];  // guards x = hi after round-off
      }
    }
  }
  // Shortest separation x_i - x_j under the periodic axes (minimum image).
  Vec<D> separation(const Vec<D>& xi, const Vec<D>& xj) const {
    Vec<D> r = xi - xj;
    for (int a = 0; a < D; ++a) {
      if (!periodic[a]) continue;
      const double L = hi[a] - lo[a];
      r[a] -= L * std::round(r[a] / L);
    }
    return r;
  }
};

}  // namespace hemosph::fluid
