// SPDX-License-Identifier: MIT
// XSPH velocity smoothing of Monaghan (1989), dissertation Eq. 3-8 (fluid/xsph.hpp), between fluid
// particles: its sum is added to dx_i/dt by the loop.
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"
#include "fluid/xsph.hpp"

namespace hemosph::fluid::pair_terms {

template <int D>
struct XsphCorrection {
  double epsilon;

  explicit XsphCorrection(const Model<D>& m) : epsilon(m.xsph_epsilon) {}

  template <class E>
  void pair(const E& e, const Self<D>& a, const Pair<D>& b, Sums<D>& s) const {
    if (epsilon == 0.0 || !a.fluid || !b.fluid) return;
    s.xsph -= xsph_weight(epsilon, b.m_j, a.rho, e.p.density[b.j], e.W.value(b.rr)) * b.vij;
  }
};

}  // namespace hemosph::fluid::pair_terms
