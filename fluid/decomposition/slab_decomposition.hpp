// SPDX-License-Identifier: MIT
// Slabs along one axis holding equal numbers of particles: the domain decomposition that the
// multi-rank run of DESIGN.md section 9 starts from (slabs along the vessel axis, as GPUSPH and
// LAMMPS's default "brick" split do along their longest axis). The cuts lie midway between the
// particle planes nearest the count quantiles, so a lattice splits between its planes; each rank's
// halo is what it must receive to evaluate its own particles: every particle of the other ranks
// (and, along a periodic axis, of the far end) within `reach` (the kernel support plus the lists'
// skin) of its slab. `hemosph check --ranks N` prints this plan and its cost.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace hemosph::fluid {

struct SlabDecomposition {
  std::vector<double> bounds;      // ranks + 1 slab bounds along the axis (the outer two the ends)
  std::vector<std::size_t> owned;  // particles of each rank
  std::vector<std::size_t> halo;   // particles each rank receives

  std::size_t ranks() const { return owned.size(); }
  std::size_t total() const {
    std::size_t n = 0;
    for (auto k : owned) n += k;
    return n;
  }
  std::size_t max_owned() const { return owned.empty() ? 0 : *std::max_element(owned.begin(), owned.end()); }
  std::size_t max_halo() const { return halo.empty() ? 0 : *std::max_element(halo.begin(), halo.end()); }
  // The largest rank over the mean, less one (0: perfectly even).
  double imbalance() const {
    return owned.empty()
               ? 0.0
               : static_cast<double>(max_owned()) * static_cast<double>(ranks()) / static_cast<double>(total()) - 1.0;
  }
  // All halos over all particles: the share of each step's state that crosses between ranks.
  double halo_fraction() const {
    std::size_t h = 0;
    for (auto k : halo) h += k;
    return total() ? static_cast<double>(h) / static_cast<double>(total()) : 0.0;
  }
};

// The first slab that lies between two others (every slab along a periodic axis) and is narrower
// than reach, or -1: its neighbours' halos would miss particles beyond it, so a run refuses it
// (fluid/decomposition/mpi_slabs.cpp) and `hemosph check --ranks` warns of it.
inline int thin_slab(const SlabDecomposition& s, double reach, bool periodic) {
  const auto n = static_cast<int>(s.ranks());
  if (n < 2) return -1;
  for (int r = 0; r < n; ++r) {
    const bool inner = periodic || (r > 0 && r + 1 < n);
    if (inner && s.bounds[static_cast<std::size_t>(r) + 1] - s.bounds[static_cast<std::size_t>(r)] < reach) return r;
  }
  return -1;
}

// coordinate: every particle's position along the axis. period: the axis's periodic interval
// [lo, hi) (every coordinate inside it), or none for an open or walled axis.
inline SlabDecomposition decompose_slabs(std::vector<double> coordinate, std::size_t ranks, double reach,
                                         std::optional<std::pair<double, double>> period = std::nullopt) {
  if (ranks == 0) throw std::invalid_argument("domain decomposition: at least one rank");
  std::sort(coordinate.begin(), coordinate.end());
  const std::size_t n = coordinate.size();
  SlabDecomposition s;
  const double inf = std::numeric_limits<double>::infinity();
  s.bounds.push_back(period ? period->first : -inf);
  std::size_t previous = 0;  // index of the first particle of the slab being cut
  for (std::size_t k = 1; k < ranks; ++k) {
    const std::size_t target = (k * n + ranks / 2) / ranks;
    // The plane boundary (an index i with c[i-1] < c[i]) nearest the quantile, past the last cut.
    const auto boundary = [&](std::size_t i) { return i > previous && i < n && coordinate[i - 1] < coordinate[i]; };
    std::size_t best = n;
    for (std::size_t d = 0; d < n && best == n; ++d) {
      if (boundary(target + d))
        best = target + d;
      else if (d <= target && boundary(target - d))
        best = target - d;
    }
    if (best == n)
      throw std::invalid_argument("domain decomposition: " + std::to_string(ranks) +
                                  " slabs need as many distinct particle planes along the axis; there are fewer");
    s.bounds.push_back(0.5 * (coordinate[best - 1] + coordinate[best]));
    previous = best;
  }
  s.bounds.push_back(period ? period->second : inf);
  // Particles with coordinate in [a, b), through the periodic wrap where there is one.
  const auto count = [&](double a, double b) -> std::size_t {
    if (!(a < b)) return 0;
    const auto in = [&](double lo, double hi) {
      return static_cast<std::size_t>(std::lower_bound(coordinate.begin(), coordinate.end(), hi) -
                                      std::lower_bound(coordinate.begin(), coordinate.end(), lo));
    };
    if (!period) return in(a, b);
    const double lo = period->first, hi = period->second, L = hi - lo;
    if (b - a >= L) return n;
    std::size_t c = 0;
    if (a < lo) c += in(a + L, hi), a = lo;
    if (b > hi) c += in(lo, b - L), b = hi;
    return c + in(a, b);
  };
  for (std::size_t r = 0; r < ranks; ++r) {
    const double a = s.bounds[r], b = s.bounds[r + 1];
    const std::size_t own = count(a, b);
    s.owned.push_back(own);
    // Below and above the slab; along a periodic axis one rank's halo is its own periodic images.
    std::size_t h = 0;
    if (period || r > 0) h += count(a - reach, a);
    if (period || r + 1 < ranks) h += count(b, b + reach);
    s.halo.push_back(std::min(h, period ? n : n - own));
  }
  return s;
}

}  // namespace hemosph::fluid
