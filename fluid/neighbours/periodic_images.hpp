// SPDX-License-Identifier: MIT
// Periodic boundaries (dissertation section 4.5.3) as ghost particles: every particle within one
// support radius of a periodic face gets a shifted copy beyond the opposite face. Axes are treated in
// turn and earlier images are imaged again, which fills edges and corners. The images are appended
// to the ghosts already there: the halo of other ranks' particles (fluid/decomposition/
// rank_exchange.hpp), whose images a periodic axis across the slabs needs as well; skip_axis is the
// axis the slabs cut (the halo brings its images). Requires each periodic length >= the radius.
#pragma once
#include <stdexcept>
#include <string>
#include <vector>

#include "fluid/domain.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid {

template <int D>
void build_periodic_images(ParticleSet<D>& p, const Domain<D>& domain, double radius, int skip_axis = -1) {
  for (int a = 0; a < D; ++a) {
    if (!domain.periodic[a] || a == skip_axis) continue;
    const double L = domain.hi[a] - domain.lo[a];
    if (L < radius)
      throw std::invalid_argument("periodic length along axis " + std::to_string(a) +
                                  " is shorter than the kernel support");
    const std::size_t candidates = p.n_total;
    const std::size_t first = p.n_total - p.n_real;
    std::vector<std::uint32_t> sources;
    std::vector<Vec<D>> shifts;
    for (std::size_t k = 0; k < candidates; ++k) {
      const double xa = p.position[k][a];
      const bool near_lo = xa < domain.lo[a] + radius, near_hi = xa >= domain.hi[a] - radius;
      if (!near_lo && !near_hi) continue;
      const std::uint32_t source = k < p.n_real ? static_cast<std::uint32_t>(k) : p.image_source[k - p.n_real];
      const Vec<D> base = p.position[k] - p.position[source];
      if (near_lo) {  // an image beyond the upper face
        sources.push_back(source);
        shifts.push_back(base);
        shifts.back()[a] += L;
      }
      if (near_hi) {  // and beyond the lower face (both when L < 2 radius)
        sources.push_back(source);
        shifts.push_back(base);
        shifts.back()[a] -= L;
      }
    }
    p.resize_images(first + sources.size());
    p.copy_images(first, sources, shifts);
  }
}

}  // namespace hemosph::fluid
