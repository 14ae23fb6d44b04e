// SPDX-License-Identifier: MIT
// Neighbour lists with a skin (Verlet 1967, Phys. Rev. 159, 98; the form of Allen & Tildesley,
// Computer Simulation of Liquids, 2nd ed. 2017, section 5.3.1): each particle of the run lists the
// particles within r + s of it, and the list serves every evaluation until some particle has moved
// more than s / 2 since the list was built (the Solver checks that). Then two particles that are
// now within r were within r + s at the build. A pass over the list tests the current distances.
// Each thread writes the rows of the blocks of particles it scans into a buffer of its own, which
// the rows then stay in (no copy into one array, no second pass): 4 bytes per candidate plus 12 per
// particle. A row's content does not depend on which thread found it, so each particle's sums run
// in the same order on any thread count or schedule.
#pragma once
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "fluid/neighbours/cell_list.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid {

template <int D>
class VerletList {
 public:
  // Lists, for each particle i of the run, every j != i within `radius` of the cell list's
  // positions, leaving out pairs of two boundary particles (no pair term acts between them).
  void build(const ParticleSet<D>& p, const CellList<D>& cells, double radius) {
    const auto n = static_cast<std::int64_t>(p.n_real);
    const std::int64_t blocks = (n + kBlock - 1) / kBlock;
    start_.resize(p.n_real);
    count_.resize(p.n_real);
    block_buffer_.resize(static_cast<std::size_t>(blocks));
    buffers_.resize(static_cast<std::size_t>(omp_get_max_threads()));
    const bool parallel = parallel_pair_loop(n);
#pragma omp parallel if (parallel)
    {
      const int t = omp_get_thread_num();
      std::vector<std::uint32_t>& buffer = buffers_[static_cast<std::size_t>(t)];
      buffer.clear();
      // Blocks one at a time: a thread whose core is taken by another process scans fewer.
#pragma omp for schedule(dynamic, 1)
      for (std::int64_t b = 0; b < blocks; ++b) {
        block_buffer_[static_cast<std::size_t>(b)] = t;
        for (std::int64_t ii = b * kBlock; ii < std::min(n, (b + 1) * kBlock); ++ii) {
          const auto i = static_cast<std::size_t>(ii);
          start_[i] = buffer.size();
          const bool fluid_i = p.is_fluid(i);
          cells.for_each_neighbour(p.position[i], radius, [&](std::uint32_t j, const Vec<D>&, double) {
            if (j != i && (fluid_i || p.is_fluid(j))) buffer.push_back(j);
          });
          count_[i] = static_cast<std::uint32_t>(buffer.size() - start_[i]);
        }
      }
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
  // The candidates of particle i.
  const std::uint32_t* begin(std::size_t i) const {
    return buffers_[static_cast<std::size_t>(block_buffer_[i / kBlock])].data() + start_[i];
  }
  const std::uint32_t* end(std::size_t i) const { return begin(i) + count_[i]; }
  std::size_t candidates() const {
    std::size_t c = 0;
    for (const auto& b : buffers_) c += b.size();
    return c;
  }
  std::size_t bytes() const {
    std::size_t b = start_.capacity() * sizeof(std::uint64_t) + count_.capacity() * sizeof(std::uint32_t);
    for (const auto& buffer : buffers_) b += buffer.capacity() * sizeof(std::uint32_t);
    return b;
  }

 private:
  static constexpr std::int64_t kBlock = 256;
  std::vector<std::uint64_t> start_;  // where particle i's row begins in its block's buffer
  std::vector<std::uint32_t> count_;  // and how many candidates it has
  std::vector<int> block_buffer_;     // the buffer (the thread) each block of kBlock particles is in
  std::vector<std::vector<std::uint32_t>> buffers_;
};

}  // namespace hemosph::fluid
