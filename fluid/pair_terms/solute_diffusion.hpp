// SPDX-License-Identifier: MIT
// Molecular diffusion of a solute carried by the fluid (fluid/solute_diffusion.hpp, the Laplacian
// of Cleary & Monaghan 1999) between fluid particles; writes dC_i/dt.
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"
#include "fluid/solute_diffusion.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct SoluteDiffusion {
  bool on;
  double diffusivity, eta2, eta2_monaghan;

  explicit SoluteDiffusion(const Model<D>& m)
      : on(m.solute),
        diffusivity(m.solute_diffusivity),
        eta2(m.viscosity_eta2 * m.h * m.h),
        eta2_monaghan(0.01 * m.h * m.h) {}

  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    p.solute.set_active(m.solute);
    p.solute_rate.set_active(m.solute);
    p.solute0.set_active(m.solute);
  }

  template <class E>
  void pair(const E& e, const Self<D>& a, const Pair<D>& b, Sums<D>& s) const {
    if (!on || !a.fluid || !b.fluid) return;
    const double inv_r2 = eta2 == eta2_monaghan ? b.inv_r2_eta2 : 1.0 / (b.r2 + eta2);
    s.dsolute +=
        solute::laplacian_term(b.m_j * e.inv_rho[b.j], e.p.solute[a.i], e.p.solute[b.j], b.r_dot_gradW, inv_r2);
  }
  void finish(const Self<D>& a, const Sums<D>& s, ParticleSet<D>& p) const {
    if (on) p.solute_rate[a.i] = a.fluid ? diffusivity * s.dsolute : 0.0;
  }
};

}  // namespace hemosph::fluid::pair_terms
