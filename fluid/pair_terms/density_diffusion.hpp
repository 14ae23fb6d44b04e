// SPDX-License-Identifier: MIT
// Density diffusion between fluid particles: the delta-SPH term of Molteni & Colagrossi (2009)
// (fluid/density/molteni_colagrossi_2009.hpp), and with gravity the hydrostatic part removed
// (Fourtakas et al. 2019, fluid/density/fourtakas_2019.hpp).
#pragma once
#include "fluid/density/fourtakas_2019.hpp"
#include "fluid/density/molteni_colagrossi_2009.hpp"
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct DensityDiffusionTerm {
  bool on;
  bool hydrostatic;  // Fourtakas's correction (it needs gravity)
  double delta_h_c0, rho0, inv_c0_squared;
  Vec<D> gravity;

  explicit DensityDiffusionTerm(const Model<D>& m)
      : on(m.diffusion != DensityDiffusion::none),
        hydrostatic(m.diffusion == DensityDiffusion::fourtakas_2019 && m.gravity.squaredNorm() > 0.0),
        delta_h_c0(m.delta * m.h * m.c0),
        rho0(m.rho0),
        inv_c0_squared(1.0 / (m.c0 * m.c0)),
        gravity(m.gravity) {}

  template <class E, class L>
  void pair(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s) const {
    if (!on) return;
    typename L::Real drho_ji = gather(e.p.density, b) - a.rho;
    if (hydrostatic) drho_ji -= density::hydrostatic_density_difference<D>(rho0, inv_c0_squared, gravity, b.r);
    s.drho += when(b.kernel && !b.wall, density::diffusion_term(delta_h_c0, drho_ji, b.r_dot_gradW, b.inv_r2_eta2,
                                                                b.m_j * gather(e.inv_rho, b)));
  }
  // Each pair once: for j the density difference changes sign (the hydrostatic part is odd in
  // r_ij too), r . grad W and 1 / (r^2 + eta^2) stay, and the volume is i's.
  template <class E, class L>
  void pair_once(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s, Sums<D, L>& r) const {
    if (!on) return;
    typename L::Real drho_ji = gather(e.p.density, b) - a.rho;
    if (hydrostatic) drho_ji -= density::hydrostatic_density_difference<D>(rho0, inv_c0_squared, gravity, b.r);
    const auto pairs = b.kernel && !b.wall;
    s.drho += when(pairs, density::diffusion_term(delta_h_c0, drho_ji, b.r_dot_gradW, b.inv_r2_eta2,
                                                  b.m_j * gather(e.inv_rho, b)));
    r.drho += when(pairs, density::diffusion_term(delta_h_c0, -drho_ji, b.r_dot_gradW, b.inv_r2_eta2, a.m * a.inv_rho));
  }
};

}  // namespace hemosph::fluid::pair_terms
