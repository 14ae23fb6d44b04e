// SPDX-License-Identifier: MIT
// Slabs for evaluating each pair once with sums that do not depend on the thread count
// (fluid/pairs_once_loop.hpp). The particles of the run are cut into slabs across the cell list's
// slowest axis (z in 3D, y in 2D: the particles are sorted by cell with that axis outermost, so a
// slab's particles are contiguous in memory and two threads' slabs share no cache lines; slabs
// across the longest axis interleaved with their neighbours' and measured 13 % slower), each at
// least the lists' radius thick, so that two particles within that radius lie in the same slab or
// in neighbouring ones. A pair is listed once, in the row of the particle in the lower slab (or of
// the lower index within a slab), so a slab's rows add shares only to particles of its own slab and
// of the next one. Each slab runs on one thread in index order; the slabs depend on the listed
// positions only (a restart rebuilds the same ones).
//
// The partition: positions binned at a quarter of the radius along the axis, bins gathered into
// slabs of at least four bins (the radius) and about n / kSlabs particles, a short last slab merged
// into the one before it. kSlabs does not depend on the thread count (that would change the sums);
// 64 leaves enough slabs to share out dynamically where the domain is deep enough.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "fluid/vec.hpp"

namespace hemosph::fluid {

template <int D>
class PairSlabs {
 public:
  static constexpr std::size_t kSlabs = 64;
  static constexpr int kBinsPerRadius = 4;

  // The slabs of positions x[0, n) for lists of the given radius.
  void assign(const Vec<D>* x, std::size_t n, double radius) {
    slab_.assign(n, 0);
    start_.assign(2, 0);
    members_.resize(n);
    if (n == 0) {
      start_[1] = 0;
      return;
    }
    Vec<D> lo = x[0], hi = x[0];
    for (std::size_t i = 1; i < n; ++i) {
      lo = lo.cwiseMin(x[i]);
      hi = hi.cwiseMax(x[i]);
    }
    const int axis = D - 1;
    const double bin = radius / kBinsPerRadius;
    const auto bins = static_cast<std::size_t>((hi[axis] - lo[axis]) / bin) + 1;
    std::vector<std::uint32_t> bin_of(n), per_bin(bins, 0);
    for (std::size_t i = 0; i < n; ++i) {
      const auto b = std::min(bins - 1, static_cast<std::size_t>((x[i][axis] - lo[axis]) / bin));
      bin_of[i] = static_cast<std::uint32_t>(b);
      ++per_bin[b];
    }
    // Bins into slabs: close a slab once it is kBinsPerRadius bins wide and holds its share.
    const std::size_t share = std::max<std::size_t>(1, n / kSlabs);
    std::vector<std::uint32_t> slab_of_bin(bins, 0);
    std::vector<std::size_t> first_bin{0};
    std::size_t held = 0;
    for (std::size_t b = 0; b < bins; ++b) {
      held += per_bin[b];
      if (b + 1 - first_bin.back() >= static_cast<std::size_t>(kBinsPerRadius) && held >= share && b + 1 < bins) {
        first_bin.push_back(b + 1);
        held = 0;
      }
    }
    if (first_bin.size() > 1 && bins - first_bin.back() < static_cast<std::size_t>(kBinsPerRadius))
      first_bin.pop_back();  // too thin: part of the slab before it
    first_bin.push_back(bins);
    const std::size_t slabs = first_bin.size() - 1;
    for (std::size_t s = 0; s < slabs; ++s)
      for (std::size_t b = first_bin[s]; b < first_bin[s + 1]; ++b) slab_of_bin[b] = static_cast<std::uint32_t>(s);
    // Each slab's particles in index order (a counting sort).
    start_.assign(slabs + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      slab_[i] = slab_of_bin[bin_of[i]];
      ++start_[slab_[i] + 1];
    }
    for (std::size_t s = 0; s < slabs; ++s) start_[s + 1] += start_[s];
    std::vector<std::uint32_t> next(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members_[next[slab_[i]]++] = static_cast<std::uint32_t>(i);
  }

  std::size_t count() const { return start_.size() - 1; }
  // The slab of particle i, and the particles of slab s in index order.
  std::uint32_t slab(std::size_t i) const { return slab_[i]; }
  const std::uint32_t* slabs() const { return slab_.data(); }
  const std::uint32_t* begin(std::size_t s) const { return members_.data() + start_[s]; }
  const std::uint32_t* end(std::size_t s) const { return members_.data() + start_[s + 1]; }
  std::size_t bytes() const {
    return (slab_.capacity() + members_.capacity() + start_.capacity()) * sizeof(std::uint32_t);
  }

 private:
  std::vector<std::uint32_t> slab_;     // each particle's slab
  std::vector<std::uint32_t> start_;    // where each slab's particles begin in members_
  std::vector<std::uint32_t> members_;  // the particles, slab by slab, in index order
};

}  // namespace hemosph::fluid
