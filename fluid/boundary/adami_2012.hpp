// SPDX-License-Identifier: MIT
// Generalised wall boundary condition of Adami, Hu & Adams (2012), J. Comput. Phys. 231:7057-7075.
// Each wall particle w takes the pressure extrapolated from the fluid around it, with the
// hydrostatic correction of the body force and wall acceleration (their Eq. 27),
//   p_w = [sum_f p_f W_wf + (g - a_w) . sum_f rho_f (x_w - x_f) W_wf] / sum_f W_wf,
// the density that pressure gives through the EOS, and for the viscous term the no-slip velocity
// v_w = 2 v_wall - sum_f v_f W_wf / sum_f W_wf (their Eq. 22-23). The continuity equation keeps the
// true wall velocity (no penetration). Unlike plain dynamic boundary particles, the wall pressure
// then follows the fluid's instead of building up from the wall's own compression.
#pragma once
#include <algorithm>
#include <cstdint>

#include "fluid/eos/eos.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/neighbours/verlet_list.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid::boundary {

// Sets density, pressure and noslip_velocity of every wall particle of the run, then of the images.
// `body` is the body acceleration felt by the fluid (gravity + driving force); walls do not accelerate.
template <class Shape, int D>
void adami_2012_wall_state(ParticleSet<D>& p, const VerletList<D>& list, const Kernel<Shape, D>& W, const Eos& eos,
                           double rho0, double background_pressure, const Vec<D>& body) {
  const auto n = static_cast<std::int64_t>(p.n_real);
  const double p_floor = eos_pressure(eos, 0.5 * rho0);
  choose_pair_schedule();
#pragma omp parallel for schedule(runtime) if (parallel_pair_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) {
    const auto w = static_cast<std::size_t>(ii);
    if (p.is_fluid(w)) continue;
    double sum_w = 0.0, sum_p = 0.0;
    Vec<D> sum_rho_r = Vec<D>::Zero(), sum_v = Vec<D>::Zero();
    list.for_each_neighbour(p, w, W.radius(), [&](std::uint32_t f, const Vec<D>& r, double r2) {
      if (!p.is_fluid(f)) return;
      const double wf = W.value(std::sqrt(r2));
      sum_w += wf;
      sum_p += p.pressure[f] * wf;
      sum_rho_r += (p.density[f] * wf) * r;  // r = x_w - x_f
      sum_v += wf * p.velocity[f];
    });
    if (sum_w > 0.0) {
      // Floored at the pressure of half the rest density: below it the EOS has no inverse (Tait at
      // -B), and a wall that far in tension means a sound speed far too low for the flow, which
      // the density band then reports as such.
      const double pw = std::max((sum_p + body.dot(sum_rho_r)) / sum_w, p_floor);
      p.pressure[w] = pw;
      p.density[w] = eos_density(eos, pw);
      p.noslip_velocity[w] = 2.0 * p.velocity[w] - sum_v / sum_w;
    } else {
      p.pressure[w] = background_pressure;
      p.density[w] = rho0;
      p.noslip_velocity[w] = p.velocity[w];
    }
  }
  p.refresh_images(p.pressure);
  p.refresh_images(p.density);
  p.refresh_images(p.noslip_velocity);
}

}  // namespace hemosph::fluid::boundary
