// SPDX-License-Identifier: MIT
// Cell-linked-list neighbour search with the sorted 64-bit cell-key method of dissertation
// section 4.3.2: key = (cell index << 32) | particle index, keys sorted (LSD radix sort on the cell
// bits, O(N)), and a cell's particles found where the high 32 bits change. Cells are half the kernel
// support wide, so the neighbours of a particle lie in the 5^D cells around it; the cells of one
// x-row are contiguous in the sorted order, so a row is one range [start(c-2), start(c+3)).
// The list keeps a copy of the positions in that order, so the distance tests stream through
// memory; only the neighbours found are looked up by index.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <stdexcept>
#include <vector>

#include "fluid/parallel.hpp"
#include "fluid/vec.hpp"

namespace hemosph::fluid {

template <int D>
class CellList {
 public:
  // A grid covering [lo, hi] for neighbours within `radius`: cells of width radius / split, searched
  // split cells deep around a particle's own cell, plus `split` + 1 empty layers of cells around the
  // grid so that the stencil never leaves it, even for a query up to one cell outside [lo, hi] (a
  // particle that moved within its neighbour list's skin). split = 2 scans 15.6 r^3 of space per
  // particle instead of 27 r^3 (3D), 42 % fewer distance tests.
  void configure(const Vec<D>& lo, const Vec<D>& hi, double radius, int split = 2) {
    split_ = split;
    margin_ = split + 1;
    cell_ = radius / split;
    inv_cell_ = 1.0 / cell_;
    std::uint64_t total = 1;
    for (int a = 0; a < D; ++a) {
      dims_[a] = static_cast<std::int64_t>(std::ceil((hi[a] - lo[a]) * inv_cell_)) + 2 * margin_;
      total *= static_cast<std::uint64_t>(dims_[a]);
    }
    if (total >= (std::uint64_t{1} << 32) - 1)
      throw std::invalid_argument("cell grid too large (more than 2^32 cells): domain too big for the kernel support");
    origin_ = lo - Vec<D>::Constant(margin_ * cell_);
    n_cells_ = static_cast<std::uint32_t>(total);
    cell_start_.assign(n_cells_ + 1, 0);
  }

  double cell_size() const { return cell_; }
  std::uint32_t cell_count() const { return n_cells_; }

  // Sorts particles [0, n) by cell. Returns the index of a particle outside the grid, if any (the
  // list is then not usable).
  std::optional<std::size_t> build(const Vec<D>* x, std::size_t n) {
    if (n >= std::numeric_limits<std::uint32_t>::max()) throw std::invalid_argument("more than 2^32 particles");
    keys_.resize(n);
    const auto ni = static_cast<std::int64_t>(n);
    std::int64_t bad = ni;  // the first particle outside the grid
#pragma omp parallel for schedule(static) reduction(min : bad) if (parallel_light_loop(ni))
    for (std::int64_t i = 0; i < ni; ++i) {
      const std::int64_t c = cell_of(x[i]);
      if (c < 0) bad = std::min(bad, i);
      keys_[i] = (static_cast<std::uint64_t>(c < 0 ? 0 : c) << 32) | static_cast<std::uint64_t>(i);
    }
    if (bad < ni) return static_cast<std::size_t>(bad);
    radix_sort_high_bits();
    order_.resize(n);
    sorted_x_.resize(n);
    xs_ = sorted_x_.data();
    // A cell's start is the first sorted key of that cell or a later one: each key that opens a new
    // cell sets the starts of the cells from just after the previous key's up to its own.
    auto cell = [&](std::int64_t k) { return static_cast<std::uint32_t>(keys_[k] >> 32); };
#pragma omp parallel for schedule(static) if (parallel_light_loop(ni))
    for (std::int64_t k = 0; k < ni; ++k) {
      order_[k] = static_cast<std::uint32_t>(keys_[k] & 0xffffffffu);
      sorted_x_[k] = x[order_[k]];
      const std::uint32_t from = k == 0 ? 0u : cell(k - 1) + 1, to = cell(k);
      for (std::uint32_t c = from; c <= to; ++c) cell_start_[c] = static_cast<std::uint32_t>(k);
    }
    for (std::uint32_t c = n == 0 ? 0u : cell(ni - 1) + 1; c <= n_cells_; ++c)
      cell_start_[c] = static_cast<std::uint32_t>(n);
    // The keys are the sort's, needed again only by the next build: released (16 bytes per particle).
    return std::nullopt;
  }

  // After the caller permuted its particles into order() (x_new[k] = x_old[order()[k]]; x is
  // x_new): the list now describes the permuted particles, with nothing re-sorted. Their positions
  // are the sorted ones, so the list reads them where they are (x, which must stay valid until the
  // next build or refresh_positions) instead of keeping a copy (24 bytes per particle in 3D).
  void adopt_permuted(const Vec<D>* x) {
    for (std::size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<std::uint32_t>(k);
    std::vector<Vec<D>>().swap(sorted_x_);
    xs_ = x;
  }

  // The listed particles moved (to x, indexed as at the build) but stay in the cells of the build:
  // the distance tests then see where they are now. A query finds every particle within radius - d
  // when none moved more than d (at most one cell) since the build. After adopt_permuted only the
  // pointer changes (x must then stay valid until the next build or refresh).
  void refresh_positions(const Vec<D>* x) {
    if (sorted_x_.empty()) {
      xs_ = x;
      return;
    }
    const auto n = static_cast<std::int64_t>(order_.size());
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
    for (std::int64_t k = 0; k < n; ++k) sorted_x_[k] = x[order_[k]];
  }

  // Bytes the list holds between builds.
  std::size_t bytes() const {
    return (keys_.capacity() + scratch_.capacity()) * sizeof(std::uint64_t) +
           (order_.capacity() + cell_start_.capacity()) * sizeof(std::uint32_t) + sorted_x_.capacity() * sizeof(Vec<D>);
  }

  // Particle indices in cell-key order.
  const std::vector<std::uint32_t>& order() const { return order_; }

  // Calls f(j, x - x_j, |x - x_j|^2) for every listed particle j with |x - x_j| < radius, where
  // radius is at most the configured radius (the positions are those of the last build or refresh).
  // f sees x's own entry too, at distance 0, if x is a listed particle.
  template <class F>
  void for_each_neighbour(const Vec<D>& x, double radius, F&& f) const {
    const double r2max = radius * radius;
    for_each_row(x, [&](std::uint32_t begin, std::uint32_t end) {
      for (std::uint32_t k = begin; k < end; ++k) {
        const Vec<D> r = x - xs_[k];
        const double r2 = r.squaredNorm();
        if (r2 < r2max) f(order_[k], r, r2);
      }
    });
  }

  // Calls row(begin, end) for each row of cells around x: together the sorted entries [begin, end)
  // (sorted_positions(), order()) hold every listed particle within the configured radius of x.
  template <class F>
  void for_each_row(const Vec<D>& x, F&& row) const {
    std::array<std::int64_t, D> c{};
    for (int a = 0; a < D; ++a) c[a] = static_cast<std::int64_t>(std::floor((x[a] - origin_[a]) * inv_cell_));
    auto one = [&](std::int64_t centre) { row(cell_start_[centre - split_], cell_start_[centre + split_ + 1]); };
    const std::int64_t w = split_;
    if constexpr (D == 2) {
      for (std::int64_t dy = -w; dy <= w; ++dy) one(c[0] + dims_[0] * (c[1] + dy));
    } else {
      for (std::int64_t dz = -w; dz <= w; ++dz)
        for (std::int64_t dy = -w; dy <= w; ++dy) one(c[0] + dims_[0] * ((c[1] + dy) + dims_[1] * (c[2] + dz)));
    }
  }
  // The listed positions in cell-key order (entry k is particle order()[k]).
  const Vec<D>* sorted_positions() const { return xs_; }

 private:
  std::int64_t cell_of(const Vec<D>& x) const {
    std::int64_t lin = 0, stride = 1;
    for (int a = 0; a < D; ++a) {
      const double s = (x[a] - origin_[a]) * inv_cell_;
      if (!(s >= margin_) || s >= static_cast<double>(dims_[a] - margin_)) return -1;  // also catches NaN
      lin += static_cast<std::int64_t>(s) * stride;
      stride *= dims_[a];
    }
    return lin;
  }

  // Stable LSD radix sort of keys_ by their high 32 bits (the low 32 bits are the particle index,
  // already ascending, so stability keeps them in order).
  void radix_sort_high_bits() {
    constexpr int kBits = 11;
    constexpr std::uint32_t kBuckets = 1u << kBits;
    int cell_bits = 1;
    while (cell_bits < 32 && (std::uint64_t{1} << cell_bits) < n_cells_) ++cell_bits;
    scratch_.resize(keys_.size());
    std::array<std::uint32_t, kBuckets> count{};
    for (int shift = 32; shift < 32 + cell_bits; shift += kBits) {
      count.fill(0);
      for (std::uint64_t k : keys_) ++count[(k >> shift) & (kBuckets - 1)];
      std::uint32_t sum = 0;
      for (auto& c : count) {
        const std::uint32_t here = c;
        c = sum;
        sum += here;
      }
      for (std::uint64_t k : keys_) scratch_[count[(k >> shift) & (kBuckets - 1)]++] = k;
      keys_.swap(scratch_);
    }
  }

  int split_ = 2, margin_ = 3;
  double cell_ = 1.0, inv_cell_ = 1.0;
  Vec<D> origin_ = Vec<D>::Zero();
  std::array<std::int64_t, D> dims_{};
  std::uint32_t n_cells_ = 0;
  std::vector<std::uint64_t> keys_, scratch_;
  std::vector<std::uint32_t> order_;
  std::vector<Vec<D>> sorted_x_;  // empty after adopt_permuted
  const Vec<D>* xs_ = nullptr;    // the listed positions in cell-key order: sorted_x_ or the caller's
  std::vector<std::uint32_t> cell_start_;
};

}  // namespace hemosph::fluid
