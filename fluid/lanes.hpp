// SPDX-License-Identifier: MIT
// The scalar forms of the operations the kernels and the pair terms are written in, so that one
// source serves the scalar pair loop (Real = double, Mask = bool) and the vector one (xsimd
// batches, fluid/pair_terms/simd_lanes.hpp, where each of these has its batch form and a branch
// becomes a select). In the scalar loop they compute what the branches they replace computed,
// bit for bit.
//   select(m, a, b)  m ? a : b
//   when(m, a)       m ? a : 0
//   any_lane(m)      whether any lane of m is set
//   lane_max, lane_min, lane_abs, lane_sqrt
//   dot(a, b)        a . b of two vectors (Eigen's here, LaneVec's in the vector loop)
#pragma once
#include <algorithm>
#include <cmath>

#include "fluid/vec.hpp"

namespace hemosph::fluid {

constexpr double select(bool m, double a, double b) { return m ? a : b; }
constexpr double when(bool m, double a) { return m ? a : 0.0; }
constexpr bool any_lane(bool m) { return m; }
constexpr double lane_max(double a, double b) { return std::max(a, b); }
constexpr double lane_min(double a, double b) { return std::min(a, b); }
inline double lane_abs(double a) { return std::abs(a); }
inline double lane_sqrt(double a) { return std::sqrt(a); }

template <int D>
Vec<D> select(bool m, const Vec<D>& a, const Vec<D>& b) {
  return m ? a : b;
}
template <int D>
double dot(const Vec<D>& a, const Vec<D>& b) {
  return a.dot(b);
}

// The mask of a pair the scalar loop hands its terms: always set (it skips pairs beyond the
// support before building them), so that when(always, x) costs nothing.
struct Always {
  constexpr operator bool() const { return true; }
};
constexpr double when(Always, double a) { return a; }

}  // namespace hemosph::fluid
