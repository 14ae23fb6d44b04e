// SPDX-License-Identifier: MIT
// Laminar viscosity (explicit): the form of Morris, Fox & Zhu (1997), Eq. 3-11
// (fluid/viscosity/morris_1997.hpp), or the central form of Monaghan (2005)
// (fluid/viscosity/monaghan_2005_central.hpp), over every pair with a fluid particle, wall pairs of
// any wall model included. A wall particle's velocity here is the wall's no-slip velocity: Morris's
// extrapolation through the wall surface, or with the Adami et al. (2012) walls the extrapolated
// velocity of fluid/boundary/adami_2012.hpp.
#pragma once
#include "fluid/model.hpp"
#include "fluid/pair_terms/pair.hpp"
#include "fluid/viscosity/monaghan_2005_central.hpp"
#include "fluid/viscosity/morris_1997.hpp"

namespace hemosph::fluid::pair_terms {

// Any = false compiles the Morris form with Morris's wall extrapolation only (the plain term set).
template <int D, bool Any = true>
struct LaminarViscosity {
  bool on;       // a laminar model of these two forms, and not left to the implicit solve
  bool central;  // monaghan_2005
  bool adami;    // the walls carry Adami's no-slip velocity
  double eta2, eta2_monaghan, beta_max;

  LaminarViscosity(const Model<D>& m, bool laminar)
      : on(laminar && (m.viscosity == ViscosityModel::morris_1997 || m.viscosity == ViscosityModel::laminar_sps ||
                       m.viscosity == ViscosityModel::monaghan_2005)),
        central(m.viscosity == ViscosityModel::monaghan_2005),
        adami(m.wall_model == WallModel::adami_2012),
        eta2(m.viscosity_eta2 * m.h * m.h),
        eta2_monaghan(0.01 * m.h * m.h),
        beta_max(m.noslip_beta_max) {}

  static void activate(const Model<D>& m, ParticleSet<D>& p) {
    p.noslip_velocity.set_active(m.wall_model == WallModel::adami_2012);
  }

  template <class E>
  void pair(const E& e, const Self<D>& a, const Pair<D>& b, Sums<D>& s) const {
    if (!on) return;
    const auto& vv = e.viscous_velocity;
    Vec<D> v_visc;
    if (!b.wall) {
      v_visc = a.vv - vv[b.j];
    } else if (Any && adami) {
      v_visc = a.fluid ? Vec<D>(a.vv - e.p.noslip_velocity[b.j]) : Vec<D>(e.p.noslip_velocity[a.i] - vv[b.j]);
    } else {  // Morris et al. (1997): the fluid velocity extrapolated through the wall surface
      v_visc = a.vv - vv[b.j];
      const std::size_t w = a.fluid ? b.j : a.i;
      const Vec<D> x_fluid_minus_wall = a.fluid ? b.r : Vec<D>(-b.r);
      const double d_fluid = x_fluid_minus_wall.dot(e.p.wall_normal[w]) - e.p.wall_distance[w];
      v_visc *= viscosity::morris_noslip_beta(d_fluid, e.p.wall_distance[w], beta_max);
    }
    const double inv_r2_visc = eta2 == eta2_monaghan ? b.inv_r2_eta2 : 1.0 / (b.r2 + eta2);
    const double mu_j = e.p.viscosity[b.j];
    if (Any && central)
      s.acc += (b.m_j * viscosity::central_coefficient<D>(a.mu, mu_j, a.inv_rho * e.inv_rho[b.j], inv_r2_visc) *
                v_visc.dot(b.r)) *
               b.gradW;
    else
      s.acc +=
          (b.m_j * viscosity::morris_coefficient(a.mu, mu_j, a.inv_rho * e.inv_rho[b.j], b.r_dot_gradW, inv_r2_visc)) *
          v_visc;
  }
};

}  // namespace hemosph::fluid::pair_terms
