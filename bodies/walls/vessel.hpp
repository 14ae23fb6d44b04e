// SPDX-License-Identifier: MIT
// A vessel along x, periodic with length L: a plane channel between walls at y = +-R(x) (2D) or a
// circular tube of radius R(x) (3D), optionally with the cosine stenosis of Varghese, Frankel &
// Fischer (2007):
//   R(x) = R0 [1 - s0 (1 + cos(2 pi (x - xc) / Ls))]  for |x - xc| <= Ls/2, R0 elsewhere,
// the throat radius being R0 (1 - 2 s0).
//
// The wall particles lie on offset surfaces of the wall, layer k at depth (k + 1/2) dp along the
// wall normal. In the meridional plane each offset curve is sampled by arc length at the spacing
// nearest to dp that closes the period, so the layers follow the throat without gaps or overlaps
// (the offsets stay regular as long as the wall's radius of curvature exceeds the wall thickness:
// at the throat of a 75 % stenosis with Ls = 4 R0 it is 1.6 R0). In 3D each sample is a ring of
// particles spaced by about dp, rings staggered by half a spacing. For a straight channel the
// particles fall on the fluid lattice x = (i + 1/2) dp.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <vector>

#include "bodies/walls/wall.hpp"

namespace hemosph::bodies {

struct VesselProfile {
  double radius = 1.0;           // R0
  double length = 1.0;           // periodic length L
  double s0 = 0.0;               // stenosis severity; 0: straight
  double center = 0.5;           // xc
  double stenosis_length = 1.0;  // Ls

  double R(double x) const {
    const double u = local(x);
    if (s0 == 0.0 || std::abs(u) > 0.5 * stenosis_length) return radius;
    return radius * (1.0 - s0 * (1.0 + std::cos(2.0 * std::numbers::pi * u / stenosis_length)));
  }
  double dR(double x) const {
    const double u = local(x);
    if (s0 == 0.0 || std::abs(u) > 0.5 * stenosis_length) return 0.0;
    const double k = 2.0 * std::numbers::pi / stenosis_length;
    return radius * s0 * k * std::sin(k * u);
  }
  double d2R(double x) const {
    const double u = local(x);
    if (s0 == 0.0 || std::abs(u) > 0.5 * stenosis_length) return 0.0;
    const double k = 2.0 * std::numbers::pi / stenosis_length;
    return radius * s0 * k * k * std::cos(k * u);
  }
  double throat_radius() const { return radius * (1.0 - 2.0 * s0); }
  // Normal distance from the wall surface of a point at (x, rho), rho = |y| or the distance from the
  // axis; positive inside the lumen (first order in the wall slope).
  double wall_distance(double x, double rho) const {
    const double slope = dR(x);
    return (R(x) - rho) / std::sqrt(1.0 + slope * slope);
  }

 private:
  // x - xc mapped into [-L/2, L/2).
  double local(double x) const {
    double u = x - center;
    u -= length * std::floor(u / length + 0.5);
    return u;
  }
};

namespace detail {

// Points on the offset curve (x, R(x)) + d n_out(x) of the meridional plane, n_out = (-R', 1)/norm,
// spaced evenly by arc length over one period. Returns (x, rho, n_x, n_rho) per point, n into the lumen.
inline std::vector<std::array<double, 4>> offset_curve(const VesselProfile& v, double d, double dp) {
  const int m = std::max(64, static_cast<int>(std::ceil(v.length / dp)) * 64);
  std::vector<double> s(static_cast<std::size_t>(m) + 1, 0.0), xs(s.size()), rs(s.size());
  auto point = [&](double x, double& px, double& pr) {
    const double slope = v.dR(x), norm = std::sqrt(1.0 + slope * slope);
    px = x - d * slope / norm;
    pr = v.R(x) + d / norm;
  };
  for (int k = 0; k <= m; ++k) {
    const double x = v.length * k / m;
    point(x, xs[static_cast<std::size_t>(k)], rs[static_cast<std::size_t>(k)]);
    if (k > 0) {
      const auto i = static_cast<std::size_t>(k);
      s[i] = s[i - 1] + std::hypot(xs[i] - xs[i - 1], rs[i] - rs[i - 1]);
    }
  }
  const double total = s.back();
  const int n = std::max(1, static_cast<int>(std::lround(total / dp)));
  std::vector<std::array<double, 4>> out;
  std::size_t seg = 0;
  for (int j = 0; j < n; ++j) {
    const double target = (j + 0.5) * total / n;
    while (seg + 1 < s.size() - 1 && s[seg + 1] < target) ++seg;
    const double t = (target - s[seg]) / (s[seg + 1] - s[seg]);
    const double x = v.length * (static_cast<double>(seg) + t) / m;  // parameter of the point
    double px, pr;
    point(x, px, pr);
    px -= v.length * std::floor(px / v.length);
    const double slope = v.dR(x), norm = std::sqrt(1.0 + slope * slope);
    out.push_back({px, pr, slope / norm, -1.0 / norm});
  }
  return out;
}

}  // namespace detail

// Wall particles of the vessel, `layers` deep.
template <int D>
std::vector<WallParticle<D>> vessel_wall(const VesselProfile& v, double dp, int layers) {
  std::vector<WallParticle<D>> out;
  for (int k = 0; k < layers; ++k) {
    const double depth = (k + 0.5) * dp;
    const auto curve = detail::offset_curve(v, depth, dp);
    for (std::size_t j = 0; j < curve.size(); ++j) {
      const auto [x, rho, nx, nrho] = curve[j];
      if constexpr (D == 2) {
        for (double side : {1.0, -1.0}) out.push_back({Vector<D>(x, side * rho), Vector<D>(nx, side * nrho), depth});
      } else {
        const int ring = std::max(3, static_cast<int>(std::lround(2.0 * std::numbers::pi * rho / dp)));
        const double stagger = (j + static_cast<std::size_t>(k)) % 2 ? 0.5 : 0.0;
        for (int q = 0; q < ring; ++q) {
          const double th = 2.0 * std::numbers::pi * (q + stagger) / ring;
          const double c = std::cos(th), s = std::sin(th);
          out.push_back({Vector<D>(x, rho * c, rho * s), Vector<D>(nx, nrho * c, nrho * s), depth});
        }
      }
    }
  }
  return out;
}

// The fluid filling the lumen, conforming to the wall: at each x = (i + 1/2) dp the cross-section
// holds round(2 R(x) / dp) particles evenly between -R(x) and R(x) (2D), or rings at
// r = (k + 1/2) dr, dr = R(x) / round(R(x) / dp), each of round(2 pi r / dp) particles (3D). So the
// outermost fluid sits half a spacing inside the wall, as the first wall layer sits half a spacing
// behind it, with no gap where a Cartesian lattice would leave one. Each particle carries its volume.
template <int D>
struct FluidPoint {
  Vector<D> position;
  double volume;
};

template <int D>
std::vector<FluidPoint<D>> vessel_fluid(const VesselProfile& v, double dp) {
  std::vector<FluidPoint<D>> out;
  const int nx = static_cast<int>(std::lround(v.length / dp));
  const double dx = v.length / nx;
  for (int i = 0; i < nx; ++i) {
    const double x = (i + 0.5) * dx, R = v.R(x);
    if constexpr (D == 2) {
      const int n = std::max(1, static_cast<int>(std::lround(2.0 * R / dp)));
      const double dy = 2.0 * R / n;
      for (int k = 0; k < n; ++k) out.push_back({Vector<D>(x, -R + (k + 0.5) * dy), dx * dy});
    } else {
      const int nr = std::max(1, static_cast<int>(std::lround(R / dp)));
      const double dr = R / nr;
      for (int k = 0; k < nr; ++k) {
        const double r = (k + 0.5) * dr;
        const int ring = std::max(1, static_cast<int>(std::lround(2.0 * std::numbers::pi * r / dp)));
        const double stagger = (i + k) % 2 ? 0.5 : 0.0;
        const double volume = dx * dr * 2.0 * std::numbers::pi * r / ring;
        for (int q = 0; q < ring; ++q) {
          const double th = 2.0 * std::numbers::pi * (q + stagger) / ring;
          out.push_back({Vector<D>(x, r * std::cos(th), r * std::sin(th)), volume});
        }
      }
    }
  }
  return out;
}

}  // namespace hemosph::bodies
