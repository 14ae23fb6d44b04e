// SPDX-License-Identifier: MIT
#include "bodies/cells/cell_contact.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>

namespace hemosph::bodies {
namespace {

// Spatial hash: a linked list per bucket, buckets = next power of two >= 2 N. Along a periodic x
// the bins are the period split into nx >= 3 equal bins of at least the cell size, and bin indices
// wrap, so the 27 bins around a node hold every node within one cell size of it (minimum image).
struct SpatialHash {
  double h, hx, period;
  int nx = 0;
  std::uint64_t mask;
  std::vector<int> head, next;
  SpatialHash(const Positions& x, double cell, double period_x = 0.0) : h(cell), hx(cell), period(period_x) {
    if (period > 0.0) {
      nx = static_cast<int>(std::floor(period / cell));
      if (nx < 3) throw std::invalid_argument("CellContact: the periodic length must hold three contact ranges");
      hx = period / nx;
    }
    std::uint64_t b = 1;
    while (b < 2 * x.size()) b <<= 1;
    mask = b - 1;
    head.assign(b, -1);
    next.assign(x.size(), -1);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto k = key(coord(x[i]));
      next[i] = head[k];
      head[k] = static_cast<int>(i);
    }
  }
  Eigen::Vector3i coord(const Eigen::Vector3d& p) const {
    return {static_cast<int>(std::floor(p.x() / hx)), static_cast<int>(std::floor(p.y() / h)),
            static_cast<int>(std::floor(p.z() / h))};
  }
  std::uint64_t key(Eigen::Vector3i c) const {
    if (nx > 0) c.x() = ((c.x() % nx) + nx) % nx;
    const std::uint64_t a = static_cast<std::uint64_t>(static_cast<std::int64_t>(c.x())) * 73856093ULL;
    const std::uint64_t b = static_cast<std::uint64_t>(static_cast<std::int64_t>(c.y())) * 19349663ULL;
    const std::uint64_t d = static_cast<std::uint64_t>(static_cast<std::int64_t>(c.z())) * 83492791ULL;
    return (a ^ b ^ d) & mask;
  }
  // The separation a - b, by the minimum image along a periodic x.
  Eigen::Vector3d separation(const Eigen::Vector3d& a, const Eigen::Vector3d& b) const {
    Eigen::Vector3d r = a - b;
    if (period > 0.0) r.x() -= period * std::round(r.x() / period);
    return r;
  }
  // Calls fn(j) for every node j in the 27 cells around p (j may repeat bucket-mates of far cells:
  // callers check the distance).
  template <class F>
  void around(const Eigen::Vector3d& p, F&& fn) const {
    const Eigen::Vector3i c = coord(p);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz)
          for (int j = head[key(c + Eigen::Vector3i(dx, dy, dz))]; j >= 0; j = next[j]) fn(j);
  }
};

}  // namespace

std::size_t CellContact::add_forces(const Positions& x, const std::vector<int>& cell_of, Positions& f) const {
  if (x.empty()) return 0;
  const SpatialHash hash(x, rc_, period_x_);
  // Gather form: each node sums the pushes of all its partners, in the fixed order of the hash's
  // lists, so the result does not depend on the thread count; the pair force of (i, j) and
  // (j, i) are computed from the same numbers with opposite sign, so the total still cancels. A
  // hash collision can map two of the 27 neighbour cells to one bucket: distinct keys only.
  std::size_t pairs = 0;
  const long n = static_cast<long>(x.size());
#pragma omp parallel for schedule(static) reduction(+ : pairs)
  for (long i = 0; i < n; ++i) {
    const Eigen::Vector3i c = hash.coord(x[i]);
    std::uint64_t seen[27];
    int nseen = 0;
    Eigen::Vector3d fi = Eigen::Vector3d::Zero();
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const std::uint64_t k = hash.key(c + Eigen::Vector3i(dx, dy, dz));
          bool dup = false;
          for (int s = 0; s < nseen; ++s) dup = dup || seen[s] == k;
          if (dup) continue;
          seen[nseen++] = k;
          for (int j = hash.head[k]; j >= 0; j = hash.next[j]) {
            if (cell_of[j] == cell_of[i]) continue;
            const Eigen::Vector3d r = hash.separation(x[i], x[j]);
            const double d2 = r.squaredNorm();
            if (d2 >= rc_ * rc_ || d2 == 0.0) continue;
            const double d = std::sqrt(d2);
            fi += (k_ * (rc_ - d) / d) * r;
            if (j > i) ++pairs;
          }
        }
    f[i] += fi;
  }
  if (wall_) {
    const CylinderWall& w = *wall_;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const Eigen::Vector3d rel = x[i] - w.axis_point;
      const Eigen::Vector3d radial = rel - rel.dot(w.axis) * w.axis;
      const double r = radial.norm();
      const double gap = w.at(rel.dot(w.axis)) - r;
      if (gap < rc_ && r > 0.0) f[i] -= (k_ * (rc_ - gap) / r) * radial;  // pushes toward the axis
    }
  }
  return pairs;
}

void CellContact::set_periodic_x(double length) {
  if (!(length >= 3.0 * rc_))
    throw std::invalid_argument("CellContact: the periodic length must hold three contact ranges");
  period_x_ = length;
}

double CellContact::min_separation(const Positions& x, const std::vector<int>& cell_of, double probe) {
  double best = std::numeric_limits<double>::infinity();
  if (x.empty()) return best;
  const SpatialHash hash(x, probe);
  for (std::size_t i = 0; i < x.size(); ++i)
    hash.around(x[i], [&](int j) {
      if (cell_of[j] != cell_of[i]) best = std::min(best, (x[i] - x[j]).norm());
    });
  return best;
}

}  // namespace hemosph::bodies
