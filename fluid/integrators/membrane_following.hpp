// SPDX-License-Identifier: MIT
// Fluid next to an immersed membrane moves with the velocity the membrane's nodes move with.
//
// An immersed-boundary membrane (coupling/immersed_boundary_peskin_2002.hpp; Peskin 2002) follows
// the fluid velocity interpolated at its nodes, a kernel average; an SPH particle follows its own
// velocity. In the continuum both are the same field, and no fluid crosses the membrane; with
// particles, each particle's velocity differs from the kernel average by the particle noise, and
// particles next to the membrane drift through it (measured: 37 % of the cell's interior particles
// exchanged in 30 ms of rbc_capillary_isph at 0.8 um). Here a particle that a node weighs
// (ParticleSet::membrane_normal set) is displaced over the step with the Shepard average of the
// fluid's mean step velocity around it,
//   u~_i = sum_j V_j W_ij (v^n_j + v^{n+1}_j) / 2 / sum_j V_j W_ij   (fluid j, i included),
// the same kind of average that moves the nodes, instead of its own (v^n_i + v^{n+1}_i) / 2: the
// particle positions near the membrane and the membrane are advected by one smooth field. Only the
// positions change (as XSPH, Monaghan 1989, with its coefficient at one and the sum normalised):
// velocities, momentum and the projection are untouched. Returns the change of each particle's
// displacement, dt (u~_i - (v^n_i + v^{n+1}_i) / 2), zero away from membranes.
#pragma once
#include <cstdint>
#include <vector>

#include "fluid/kernels/kernel.hpp"
#include "fluid/neighbours/verlet_list.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid::integrators {

template <class Shape, int D>
std::vector<Vec<D>> membrane_following(const ParticleSet<D>& p, const VerletList<D>& list, double h, double dt) {
  std::vector<Vec<D>> out(p.n_real, Vec<D>::Zero());
  if (!p.membrane_normal.active()) return out;
  const Kernel<Shape, D> W(h);
  // The images and the halo hold their sources' velocity and start-of-step velocity (the caller
  // refreshes both).
  auto mean_velocity = [&](std::size_t j) -> Vec<D> { return 0.5 * (p.velocity0[j] + p.velocity[j]); };
  const auto n = static_cast<std::int64_t>(p.n_real);
#pragma omp parallel for schedule(static) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto i = static_cast<std::size_t>(ii);
    if (!p.is_fluid(i) || p.membrane_normal[i].squaredNorm() == 0.0) continue;
    const Vec<D> own = mean_velocity(i);
    double weight = p.mass[i] / p.density[i] * W.value(0.0);
    Vec<D> sum = weight * own;
    list.for_each_neighbour(p, i, W.radius(), [&](std::uint32_t j, const Vec<D>&, double r2) {
      if (j == i || !p.is_fluid(j)) return;
      const double w = p.mass[j] / p.density[j] * W.value(std::sqrt(r2));
      weight += w;
      sum += w * mean_velocity(j);
    });
    out[i] = dt * (sum / weight - own);
  }
  return out;
}

}  // namespace hemosph::fluid::integrators
