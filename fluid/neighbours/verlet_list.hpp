// SPDX-License-Identifier: MIT
// Neighbour lists with a skin (Verlet 1967, Phys. Rev. 159, 98; the form of Allen & Tildesley,
// Computer Simulation of Liquids, 2nd ed. 2017, section 5.3.1): each particle of the run lists the
// particles within r + s of it, and the list serves every evaluation until some particle has moved
// more than s / 2 since the list was built (the Solver checks that). Then two particles that are
// now within r were within r + s at the build. A pass over the list tests the current distances.
// The rows of each block of 256 particles are one array of their exact size (one pass: a thread
// scans a block into a scratch array, then copies it): 4 bytes per candidate plus 8 per particle.
// A row's content does not depend on which thread found it, so each particle's sums run in the
// same order on any thread count or schedule.
// Half lists (build with once = true; fluid/pairs_once_loop.hpp): each pair of two particles of the
// run is listed once, in the row of the particle in the lower slab (fluid/neighbours/pair_slabs.hpp),
// or of the lower index within one slab; pairs with a periodic image stay in the row of the particle
// of the run (its partner's source lists the pair with the other image).
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

#include "fluid/neighbours/cell_list.hpp"
#include "fluid/neighbours/pair_slabs.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid {

template <int D>
class VerletList {
 public:
  // Lists, for each particle i of the run, every j != i within `radius` of the cell list's
  // positions, leaving out pairs of two boundary particles (no pair term acts between them).
  // min_slabs > 0: half lists over slabs of the present positions where there are at least that
  // many slabs (fluid/pair_terms/term_set.hpp, pairs_once_slabs), else full lists.
  void build(const ParticleSet<D>& p, const CellList<D>& cells, double radius, std::size_t min_slabs = 0) {
    once_ = false;
    if (min_slabs > 0) {
      slabs_.assign(p.position.data().data(), p.n_real, radius);
      once_ = slabs_.count() >= min_slabs;
    }
    if (once_) {
      scan<true>(p, cells, radius);
    } else {
      slabs_ = PairSlabs<D>{};
      rank_ = {};
      scan<false>(p, cells, radius);
    }
    split_work(omp_get_max_threads());
  }

  // Particles [first, last) of thread t of T: contiguous shares of about equal work (candidates
  // plus a per-particle part), so that a static split is balanced where the particles' neighbour
  // counts differ (walls, free surfaces). Equal counts of particles for a team size the lists
  // were not split for.
  std::pair<std::size_t, std::size_t> share(int t, int T) const {
    if (T == 1) return {0, rows()};
    if (static_cast<std::size_t>(T) + 1 != splits_.size()) return {rows() * t / T, rows() * (t + 1) / T};
    return {splits_[static_cast<std::size_t>(t)], splits_[static_cast<std::size_t>(t) + 1]};
  }

  // Inside a parallel region: f(i) for this thread's particles, its share() while the cores are
  // free (the same particles at every evaluation, which keeps its caches), chunks of kPairChunk
  // handed out dynamically while one is contended (parallel.hpp). Every thread must call it.
  template <class F>
  void for_each_of_this_thread(bool contended, F&& f) const {
    if (contended) {
      const auto n = static_cast<std::int64_t>(rows());
#pragma omp for schedule(dynamic, kPairChunk) nowait
      for (std::int64_t ii = 0; ii < n; ++ii) f(static_cast<std::size_t>(ii));
    } else {
      const auto [first, last] = share(omp_get_thread_num(), omp_get_num_threads());
      for (std::size_t i = first; i < last; ++i) f(i);
    }
  }

  // Calls f(j, x_i - x_j, |x_i - x_j|^2) for every listed j within `radius` of particle i where
  // both are now (i itself and boundary-boundary pairs are not listed), in the listed order.
  // radius: at most the support the lists were built for (their radius less the skin).
  template <class F>
  void for_each_neighbour(const ParticleSet<D>& p, std::size_t i, double radius, F&& f) const {
    const double r2max = radius * radius;
    const Vec<D> xi = p.position[i];
    for (const std::uint32_t *jp = begin(i), *row_end = end(i); jp != row_end; ++jp) {
      const Vec<D> r = xi - p.position[*jp];
      const double r2 = r.squaredNorm();
      if (r2 < r2max) f(*jp, r, r2);
    }
  }

  std::size_t rows() const { return count_.size(); }
  // Whether the rows are half lists, and their slabs.
  bool once() const { return once_; }
  const PairSlabs<D>& slabs() const { return slabs_; }
  // The candidates of particle i.
  const std::uint32_t* begin(std::size_t i) const {
    return block_rows_[i / static_cast<std::size_t>(kBlock)].data() + start_[i];
  }
  const std::uint32_t* end(std::size_t i) const { return begin(i) + count_[i]; }
  std::size_t bytes() const {
    std::size_t b = (start_.capacity() + count_.capacity()) * sizeof(std::uint32_t);
    for (const auto& rows : block_rows_) b += rows.capacity() * sizeof(std::uint32_t) + sizeof(rows);
    return b + slabs_.bytes() + rank_.capacity() * sizeof(std::uint64_t);
  }

 private:
  template <bool Once>
  void scan(const ParticleSet<D>& p, const CellList<D>& cells, double radius) {
    const auto n = static_cast<std::int64_t>(p.n_real);
    const std::int64_t blocks = (n + kBlock - 1) / kBlock;
    start_.resize(p.n_real);
    count_.resize(p.n_real);
    block_rows_.resize(static_cast<std::size_t>(blocks));
    const bool parallel = parallel_pair_loop(n);
    const double r2max = radius * radius;
    const Vec<D>* xs = cells.sorted_positions();
    const std::uint32_t* order = cells.order().data();
    const std::uint8_t* kind = p.kind.data().data();
    const auto fluid = static_cast<std::uint8_t>(Kind::fluid);
    // Half lists: each candidate's rank (slab, then index; an image's above all) in the cell
    // list's order, so that keeping the pair is one comparison with the row's own rank.
    if constexpr (Once) {
      rank_.resize(p.n_total);
      const auto entries = static_cast<std::int64_t>(p.n_total);
#pragma omp parallel for schedule(static) if (parallel_light_loop(entries))
      for (std::int64_t k = 0; k < entries; ++k) {
        const std::uint32_t j = order[k];
        rank_[static_cast<std::size_t>(k)] = j < p.n_real ? rank_of(j) : ~std::uint64_t{0};
      }
    }
    const std::uint64_t* rank = rank_.data();
#pragma omp parallel if (parallel)
    {
      std::vector<std::uint32_t> scratch;  // one block's rows, then copied to their exact size
      // Blocks one at a time: a thread whose core is taken by another process scans fewer.
#pragma omp for schedule(dynamic, 1)
      for (std::int64_t b = 0; b < blocks; ++b) {
        std::size_t used = 0;
        for (std::int64_t ii = b * kBlock; ii < std::min(n, (b + 1) * kBlock); ++ii) {
          const auto i = static_cast<std::size_t>(ii);
          const auto self = static_cast<std::uint32_t>(i);
          const Vec<D> xi = p.position[i];
          const bool fluid_i = kind[i] == fluid;
          [[maybe_unused]] const std::uint64_t rank_i = Once ? rank_of(self) : 0;
          start_[i] = static_cast<std::uint32_t>(used);
          // Each candidate written, and kept by advancing past it: no branch to mispredict.
          cells.for_each_row(xi, [&](std::uint32_t begin, std::uint32_t end) {
            if (scratch.size() < used + (end - begin)) scratch.resize(2 * (used + (end - begin)));
            std::uint32_t* out = scratch.data();
            for (std::uint32_t k = begin; k < end; ++k) {
              const std::uint32_t j = order[k];
              out[used] = j;
              const bool near = (xi - xs[k]).squaredNorm() < r2max;
              if constexpr (Once)  // the lower rank's row (which also leaves out j = i)
                used += near & (rank[k] > rank_i) & (fluid_i | (kind[j] == fluid));
              else
                used += near & (fluid_i ? j != self : kind[j] == fluid);
            }
          });
          count_[i] = static_cast<std::uint32_t>(used - start_[i]);
        }
        // A block that outgrows its array gets 1/8 to spare: fewer reallocations as particles move
        // (each leaves a hole in the heap).
        std::vector<std::uint32_t>& rows = block_rows_[static_cast<std::size_t>(b)];
        if (rows.capacity() < used) rows.reserve(used + used / 8);
        rows.assign(scratch.begin(), scratch.begin() + static_cast<std::ptrdiff_t>(used));
      }
    }
  }
  std::uint64_t rank_of(std::uint32_t i) const { return (std::uint64_t{slabs_.slab(i)} << 32) | i; }

  void split_work(int T) {
    constexpr double kPerParticle = 8.0;  // the work of a particle beyond its candidates, in candidates
    double total = 0.0;
    for (std::uint32_t c : count_) total += c + kPerParticle;
    splits_.assign(static_cast<std::size_t>(T) + 1, rows());
    splits_[0] = 0;
    double sum = 0.0;
    int t = 1;
    for (std::size_t i = 0; i < rows() && t < T; ++i) {
      sum += count_[i] + kPerParticle;
      while (t < T && sum >= total * t / T) splits_[static_cast<std::size_t>(t++)] = i + 1;
    }
  }

  static constexpr std::int64_t kBlock = 256;
  std::vector<std::uint32_t> start_;                    // where particle i's row begins in its block's rows
  std::vector<std::uint32_t> count_;                    // and how many candidates it has
  std::vector<std::vector<std::uint32_t>> block_rows_;  // the rows of each block of kBlock particles
  std::vector<std::size_t> splits_;                     // share(): the first particle of each thread's share
  bool once_ = false;
  PairSlabs<D> slabs_;               // of half lists
  std::vector<std::uint64_t> rank_;  // of half lists: scan()'s ranks in the cell list's order
};

}  // namespace hemosph::fluid
