// SPDX-License-Identifier: MIT
// The sums particle shifting (Lind et al. 2012, fluid/shifting_lind_2012.hpp) and the void
// diagnostics need, over a fluid particle's neighbours, walls included: the concentration gradient
// grad C_i = sum_j V_j grad_i W_ij (Eq. 4-11), the divergence of position
// div r_i = -sum_j V_j r_ij . grad_i W_ij (Eq. 4-15), and the kernel sum C_i = sum_j V_j W_ij with
// the particle's own entry (1 inside uniform fluid, lower in voids and at free surfaces).
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct ShiftingDiagnostics {
  bool shifting;  // the gradient and divergence (Model::shifting)
  bool on;        // any of the three (shifting or Model::concentration)

  explicit ShiftingDiagnostics(const Model<D>& m) : shifting(m.shifting), on(m.shifting || m.concentration) {}

  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    p.concentration_gradient.set_active(m.shifting);
    p.position_divergence.set_active(m.shifting);
    p.concentration.set_active(m.shifting || m.concentration);
  }

  template <class E>
  void start(const E& e, const Self<D>& a, Sums<D>& s) const {
    s.conc = a.fluid ? e.p.mass[a.i] * a.inv_rho * e.W.value(0.0) : 0.0;
  }
  template <class E, class L>
  void pair(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s) const {
    if (!on || !a.fluid) return;
    const typename L::Real V_j = when(b.active, b.m_j * gather(e.inv_rho, b));
    s.grad_c += V_j * b.gradW;
    s.divergence -= V_j * b.r_dot_gradW;
    s.conc += V_j * e.W.value(b.rr);
  }
  // Each pair once: j's sums are fluid j's, with i's volume (grad_j W_ji = -grad_i W_ij).
  template <class E, class L>
  void pair_once(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s, Sums<D, L>& r) const {
    if (!on) return;
    using Real = typename L::Real;
    const Real W_ij = e.W.value(b.rr);
    if (a.fluid) {
      const Real V_j = when(b.active, b.m_j * gather(e.inv_rho, b));
      s.grad_c += V_j * b.gradW;
      s.divergence -= V_j * b.r_dot_gradW;
      s.conc += V_j * W_ij;
    }
    const Real V_i = when(b.active && b.fluid, a.m * a.inv_rho);
    r.grad_c -= V_i * b.gradW;
    r.divergence -= V_i * b.r_dot_gradW;
    r.conc += V_i * W_ij;
  }
  void settle(const Self<D>& a, ParticleSet<D>& p) const {
    if (a.fluid) return;
    if (shifting) p.position_divergence[a.i] = static_cast<double>(D);
    if (on) p.concentration[a.i] = 1.0;
  }
  void finish(const Self<D>& a, const Sums<D>& s, ParticleSet<D>& p) const {
    if (shifting) {
      p.concentration_gradient[a.i] = s.grad_c;
      p.position_divergence[a.i] = a.fluid ? s.divergence : static_cast<double>(D);
    }
    if (on) p.concentration[a.i] = a.fluid ? s.conc : 1.0;
  }
};

}  // namespace hemosph::fluid::pair_terms
