// SPDX-License-Identifier: MIT
// Continuity equation, dissertation Eq. 2-43: drho_i/dt = sum_j m_j v_ij . grad_i W_ij, over the
// kernel pairs (wall particles of kernel walls included, with their own motion as v_j). It also
// writes the density rate of the evaluation, the sum of every term that added to drho (the density
// diffusion); with the density by summation (Eq. 2-38) the rate is zero.
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct Continuity {
  bool rate = true;  // false: DensityModel::summation, the density is not integrated

  explicit Continuity(const Model<D>& m) : rate(m.density == DensityModel::continuity) {}

  template <class E, class L>
  void pair(const E&, const Self<D, L>&, const Pair<D, L>& b, Sums<D, L>& s) const {
    s.drho += when(b.kernel, b.m_j * dot(b.v_kin, b.gradW));
  }
  // Each pair once: the same v_ij . grad_i W_ij for j (v_ji . grad_j W_ji), with i's mass.
  template <class E, class L>
  void pair_once(const E&, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s, Sums<D, L>& r) const {
    const typename L::Real q = when(b.kernel, dot(b.v_kin, b.gradW));
    s.drho += b.m_j * q;
    r.drho += a.m * q;
  }
  void finish(const Self<D>& a, const Sums<D>& s, ParticleSet<D>& p) const {
    p.density_rate[a.i] = rate ? s.drho : 0.0;
  }
  void settle(const Self<D>& a, ParticleSet<D>& p) const {
    if (!rate) p.density_rate[a.i] = 0.0;
  }
};

}  // namespace hemosph::fluid::pair_terms
