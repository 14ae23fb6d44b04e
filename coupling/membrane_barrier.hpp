// SPDX-License-Identifier: MIT
// A one-sided barrier that holds the fluid off a closed membrane whose interior is empty: every
// fluid particle closer than `range` r0 to a membrane's surface (its triangles, not only its
// vertices), or inside it, is pushed outward with the acceleration
//   a(s) = beta c0^2 / r0 (1 - s / r0),   s < r0,
// s the particle's signed distance from its nearest triangle (positive outside, along the
// membrane's interpolated vertex normal at the nearest point), c0 the fluid's sound speed and beta
// the barrier's strength; the reaction goes to the triangle's three nodes by the nearest point's
// barycentric weights, so the pair sums to zero and the force ledger balances.
//
// Why: the marker coupling (cell_markers.hpp) makes each membrane vertex one boundary particle
// with nothing behind it. At spacings where the vertices are 0.7-1.4 dp apart, the markers'
// pressure equals the fluid's, and a uniform pressure pushes a particle beside a half-empty kernel
// through the gaps (docs/validation.md, the Fahraeus-Lindqvist row): a quarter of the cells'
// volume filled with fluid in 24 ms. The barrier is the form Monaghan & Kos (1999) use for
// boundary particles (a repulsion along the wall normal, dissertation Eq. 4-19..4-21), taken from
// the surface itself and applied one-sidedly: a particle on the inner side is pushed out, never
// further in. The strength is in units of the fluid's stiffness: a particle pushed in by a
// pressure excess rho c0^2 delta across a kernel width h (acceleration c0^2 delta / h) enters the
// range by r0 - s = delta r0^2 / (beta h), 0.005 dp at delta = 1 %, beta = 1, r0 = 0.8 dp,
// h = 1.3 dp: the weakly compressible fluid's density variations never push it through. Its own oscillation,
// omega = sqrt(beta) c0 / r0, is resolved by the acoustic step (omega dt = 0.25 sqrt(beta) h / r0
// at Courant 0.25) for beta up to about 20 at r0 = 0.8 dp, h = 1.3 dp.
//
// Which particle sees which triangle: each fluid particle (or periodic image) within the reach of
// a triangle is tested against it; a particle keeps its nearest triangle over all of them
// (ties broken by the triangle's index, so the result does not depend on the thread count), and
// an image's push goes to its source particle.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <omp.h>

#include "bodies/cells/closest_point_on_triangle.hpp"
#include "fluid/domain.hpp"
#include "fluid/neighbours/cell_list.hpp"
#include "fluid/particles.hpp"

namespace hemosph::coupling {

class MembraneBarrier {
 public:
  // range (m), strength beta (dimensionless), the fluid's sound speed (m/s) and domain (periodic axes).
  void configure(double range, double strength, double sound_speed, const fluid::Domain<3>& domain) {
    if (!(range > 0.0) || !(strength > 0.0) || !(sound_speed > 0.0))
      throw std::invalid_argument("membrane barrier: range, strength and sound speed must be positive");
    range_ = range;
    strength_ = strength;
    c0_ = sound_speed;
    domain_ = domain;
  }
  bool on() const { return range_ > 0.0; }
  double range() const { return range_; }

  // Pushes the fluid off the membranes: x the nodes (m), cells after cell (cell c's nodes from
  // offsets[c]), normals their outward unit normals, triangles the mesh every cell shares. Adds
  // to the particles' acceleration (and to boundary_acceleration, the ledger's fluid side, where
  // it is kept); the reactions on the nodes (N) are in reactions().
  void apply(fluid::ParticleSet<3>& p, const fluid::CellList<3>& cells, const std::vector<Eigen::Vector3d>& x,
             const std::vector<Eigen::Vector3d>& normals, const std::vector<std::size_t>& offsets,
             const std::vector<std::array<int, 3>>& triangles) {
    const std::size_t n_cells = offsets.size() - 1, n_tri = triangles.size();
    const auto n_queries = static_cast<std::int64_t>(n_cells * n_tri);
    // Per thread: each triangle's candidates, in the triangles' order.
    std::vector<std::vector<Candidate>> found(static_cast<std::size_t>(omp_get_max_threads()));
#pragma omp parallel
    {
      std::vector<Candidate>& mine = found[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
      for (std::int64_t q = 0; q < n_queries; ++q) {
        const auto c = static_cast<std::size_t>(q) / n_tri, t = static_cast<std::size_t>(q) % n_tri;
        const std::size_t o = offsets[c];
        std::array<Eigen::Vector3d, 3> v;
        for (int k = 0; k < 3; ++k) v[k] = x[o + static_cast<std::size_t>(triangles[t][k])];
        // The triangle taken to the image of it whose centroid lies in the domain: the fluid
        // (with its periodic images) is there.
        const Eigen::Vector3d centre = (v[0] + v[1] + v[2]) / 3.0;
        Eigen::Vector3d wrapped = centre;
        domain_.wrap(wrapped);
        const Eigen::Vector3d shift = wrapped - centre;
        double reach = 0.0;
        for (auto& vk : v) vk += shift, reach = std::max(reach, (vk - wrapped).norm());
        reach += range_;
        if (reach > 2.0 * cells.cell_size())
          throw std::runtime_error("membrane barrier: a triangle reaches farther than the neighbour grid (" +
                                   std::to_string(reach) + " m); refine the membrane or lower cells.barrier_range");
        cells.for_each_neighbour(wrapped, reach, [&](std::uint32_t j, const fluid::Vec<3>&, double) {
          if (!p.is_fluid(j)) return;
          const bodies::TrianglePoint tp = bodies::closest_point_on_triangle(p.position[j], v[0], v[1], v[2]);
          const Eigen::Vector3d d = p.position[j] - tp.point;
          const double d2 = d.squaredNorm();
          if (d2 >= range_ * range_) return;  // no push; the nearest triangle, if within range, is kept
          mine.push_back({j, static_cast<std::uint32_t>(q), d2, tp});
        });
      }
    }
    // Each source particle's nearest triangle.
    best_.assign(p.n_real, kNone);
    picked_.clear();
    for (const auto& list : found)
      for (const Candidate& k : list) {
        const std::uint32_t src = k.j < p.n_real ? k.j : p.image_source[k.j - p.n_real];
        std::uint32_t& b = best_[src];
        if (b == kNone) {
          b = static_cast<std::uint32_t>(picked_.size());
          picked_.push_back(k);
        } else if (k.d2 < picked_[b].d2 || (k.d2 == picked_[b].d2 && k.query < picked_[b].query)) {
          picked_[b] = k;
        }
      }
    reactions_.assign(x.size(), Eigen::Vector3d::Zero());
    on_fluid_.setZero();
    inside_ = 0;
    const bool ledger = p.boundary_acceleration.active();
    for (const Candidate& k : picked_) {
      const std::size_t c = k.query / n_tri, t = k.query % n_tri, o = offsets[c];
      Eigen::Vector3d nq = Eigen::Vector3d::Zero();
      for (int v = 0; v < 3; ++v) nq += k.at.weight[v] * normals[o + static_cast<std::size_t>(triangles[t][v])];
      nq.normalize();
      const Eigen::Vector3d d = p.position[k.j] - k.at.point;  // the image's, for an image
      const double dist = std::sqrt(k.d2);
      const double s = d.dot(nq) >= 0.0 ? dist : -dist;
      if (s >= range_) continue;
      if (s < 0.0) ++inside_;
      // Outside: along the distance's own gradient; inside (or on the surface): along the normal.
      const Eigen::Vector3d dir = s > 1e-12 * range_ ? Eigen::Vector3d(d / dist) : nq;
      const double a = strength_ * c0_ * c0_ / range_ * (1.0 - s / range_);
      const std::size_t i = k.j < p.n_real ? k.j : p.image_source[k.j - p.n_real];
      const Eigen::Vector3d acc = a * dir;
      p.acceleration[i] += acc;
      if (ledger) p.boundary_acceleration[i] += acc;
      const Eigen::Vector3d F = p.mass[i] * acc;
      on_fluid_ += F;
      for (int v = 0; v < 3; ++v) reactions_[o + static_cast<std::size_t>(triangles[t][v])] -= k.at.weight[v] * F;
    }
  }

  const std::vector<Eigen::Vector3d>& reactions() const { return reactions_; }
  Eigen::Vector3d on_fluid() const { return on_fluid_; }
  // Fluid particles found on the inner side of a membrane (within the range) in the last apply.
  std::size_t inside() const { return inside_; }

 private:
  struct Candidate {
    std::uint32_t j, query;  // the particle (or image) and the triangle (cell * triangles + t)
    double d2;               // squared distance to the triangle
    bodies::TrianglePoint at;
  };
  static constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

  double range_ = 0.0, strength_ = 0.0, c0_ = 0.0;
  fluid::Domain<3> domain_;
  std::vector<std::uint32_t> best_;
  std::vector<Candidate> picked_;
  std::vector<Eigen::Vector3d> reactions_;
  Eigen::Vector3d on_fluid_ = Eigen::Vector3d::Zero();
  std::size_t inside_ = 0;
};

}  // namespace hemosph::coupling
