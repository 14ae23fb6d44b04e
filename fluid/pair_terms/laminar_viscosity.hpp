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
    // Morris's extrapolation reads the wall surface (the implicit solve's too).
    const bool laminar = m.viscosity == ViscosityModel::morris_1997 || m.viscosity == ViscosityModel::laminar_sps ||
                         m.viscosity == ViscosityModel::monaghan_2005;
    if ((laminar && m.wall_model != WallModel::adami_2012) || m.implicit_viscosity) p.hold_wall_geometry();
  }

  template <class E, class L>
  void pair(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s) const {
    if (!on) return;
    const auto [v_visc, inv_r2_visc, mu_j, inv_rho_i_rho_j] = shared(e, a, b);
    if constexpr (Any) {
      if (central) {
        s.acc += when(b.active, b.m_j * viscosity::central_coefficient<D>(a.mu, mu_j, inv_rho_i_rho_j, inv_r2_visc) *
                                    dot(v_visc, b.r)) *
                 b.gradW;
        return;
      }
    }
    s.acc +=
        when(b.active, b.m_j * viscosity::morris_coefficient(a.mu, mu_j, inv_rho_i_rho_j, b.r_dot_gradW, inv_r2_visc)) *
        v_visc;
  }
  // Each pair once: both forms are odd in v_ij with coefficients symmetric in i and j (a wall
  // pair's extrapolated velocity too: the same beta from both sides).
  template <class E, class L>
  void pair_once(const E& e, const Self<D, L>& a, const Pair<D, L>& b, Sums<D, L>& s, Sums<D, L>& r) const {
    if (!on) return;
    using Real = typename L::Real;
    const auto [v_visc, inv_r2_visc, mu_j, inv_rho_i_rho_j] = shared(e, a, b);
    if constexpr (Any) {
      if (central) {
        const Real c = when(
            b.active, viscosity::central_coefficient<D>(a.mu, mu_j, inv_rho_i_rho_j, inv_r2_visc) * dot(v_visc, b.r));
        s.acc += (b.m_j * c) * b.gradW;
        r.acc -= (a.m * c) * b.gradW;
        return;
      }
    }
    const Real c =
        when(b.active, viscosity::morris_coefficient(a.mu, mu_j, inv_rho_i_rho_j, b.r_dot_gradW, inv_r2_visc));
    s.acc += (b.m_j * c) * v_visc;
    r.acc -= (a.m * c) * v_visc;
  }

 private:
  // What both forms read of a pair: v_i - v_j as the viscous terms see it, 1 / (r^2 + eta^2), mu_j
  // and 1 / (rho_i rho_j).
  template <class E, class L>
  auto shared(const E& e, const Self<D, L>& a, const Pair<D, L>& b) const {
    using Real = typename L::Real;
    struct Shared {
      typename L::template Vector<D> v_visc;
      Real inv_r2_visc, mu_j, inv_rho_i_rho_j;
    };
    return Shared{velocity_difference(e, a, b), eta2 == eta2_monaghan ? b.inv_r2_eta2 : Real(1.0 / (b.r2 + eta2)),
                  gather(e.p.viscosity, b), a.inv_rho * gather(e.inv_rho, b)};
  }
  // v_i - v_j as the viscous terms see it: the current or Verlet's lagged velocity, a wall
  // particle's no-slip velocity.
  template <class E, class L>
  typename L::template Vector<D> velocity_difference(const E& e, const Self<D, L>& a, const Pair<D, L>& b) const {
    using V = typename L::template Vector<D>;
    const auto& vv = e.viscous_velocity;
    // v_i - v_j again where the viscous terms see the current velocity (not Verlet's lagged one):
    // the vector loop saves the gathers.
    V v_visc = &vv == &e.p.velocity ? b.vij : V(a.vv - gather(vv, b));
    if (any_lane(b.wall)) v_visc = select(b.wall, wall_velocity(e, a, b, v_visc), v_visc);
    return v_visc;
  }
  // v_i - v_j of a wall pair: with Adami's walls the wall's no-slip velocity, else Morris et al.
  // (1997): the fluid velocity extrapolated through the wall surface (v_ij = the fluid pair's).
  template <class E, class L, class V>
  V wall_velocity(const E& e, const Self<D, L>& a, const Pair<D, L>& b, const V& v_ij) const {
    if constexpr (Any) {
      if (adami)
        return a.fluid ? V(a.vv - gather(e.p.noslip_velocity, b))
                       : V(broadcast(b, e.p.noslip_velocity[a.i]) - gather(e.viscous_velocity, b));
    }
    // The wall particle w is j seen from fluid i, i itself seen from a fluid j.
    const V normal = a.fluid ? V(gather(e.p.wall_normal, b)) : V(broadcast(b, e.p.wall_normal[a.i]));
    const typename L::Real d_wall = a.fluid ? gather(e.p.wall_distance, b) : broadcast(b, e.p.wall_distance[a.i]);
    const V x_fluid_minus_wall = a.fluid ? b.r : V(-b.r);
    const typename L::Real d_fluid = dot(x_fluid_minus_wall, normal) - d_wall;
    return viscosity::morris_noslip_beta(d_fluid, d_wall, beta_max) * v_ij;
  }
};

}  // namespace hemosph::fluid::pair_terms
