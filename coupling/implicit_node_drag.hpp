// SPDX-License-Identifier: MIT
// Semi-implicit immersed-boundary step for a stiff membrane: the node positions at the end of the
// step solve
//     X = X0 + dt U + (dt / zeta) (F(X) - F(X0)),
// where U is the fluid velocity interpolated at the nodes (the fluid's response to the forces F(X0)
// it was given) and zeta a local drag coefficient per node: the last term is the fluid's response to
// the change of the membrane's force over the step, taken as a local Stokes drag and made implicit.
// For a membrane mode of stiffness k whose true drag is zeta_t, one step multiplies its amplitude by
//     g = (1 + a - b) / (1 + a),    a = dt k / zeta,  b = dt k / zeta_t,
// so |g| <= 1 at every dt whenever zeta <= 2 zeta_t: a drag estimated low keeps every stiff mode
// stable (it then relaxes over a few steps instead of one), while the explicit step (zeta -> inf) is
// bounded by dt < 2 zeta_t / k. The equilibrium is unchanged (the last term vanishes at rest), a
// uniform flow still carries every node exactly (F is invariant under translation), and the
// momentum exchanged with the fluid stays F spread (the correction only moves the nodes).
// This is the "implicit treatment of the node-fluid drag" in the spirit of the semi-implicit IB
// methods (Newren, Fogelson, Guy & Kirby 2007, J. Comput. Phys. 222:702), with the fluid's mobility
// replaced by a local drag so that each membrane is solved on its own.
// Linearly implicit (Rosenbrock-Euler): F(X) - F(X0) ~ -K (X - X0) with K = -dF/dX at X0, so that
//     (I + (dt/zeta) K) (X - X0) = dt U,
// one linear system per step, K applied matrix-free by differences of F, solved by conjugate
// gradients truncated at a direction of non-positive curvature (Steihaug 1983): where compressed
// springs or a buckling fold make K negative, those directions stay explicit (their growth is the
// physical instability, which the fully implicit equation would turn singular: a Newton solve of it
// measured failing as a capillary cell's parachute formed). A step moves nodes by ~1 % of an edge,
// so the linearisation error is small.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace hemosph::coupling {

struct ImplicitDragResult {
  int cg = 0;              // conjugate-gradient iterations
  bool truncated = false;  // stopped at non-positive curvature
};

// force(X, F): the membrane's node forces F at positions X (same units as zeta * X / dt).
// tol: relative residual of the linear system.
template <class Force>
ImplicitDragResult implicit_node_drag(std::vector<Eigen::Vector3d>& X, const std::vector<Eigen::Vector3d>& X0,
                                      const std::vector<Eigen::Vector3d>& U, double dt, double zeta, Force&& force,
                                      double tol = 1e-6, int max_cg = 300) {
  using V = std::vector<Eigen::Vector3d>;
  const std::size_t n = X0.size();
  const double c = dt / zeta;
  V F0(n), d(n, Eigen::Vector3d::Zero()), z(n), p(n), q(n), Xe(n), Fe(n);
  force(X0, F0);
  auto dot = [n](const V& a, const V& b) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += a[i].dot(b[i]);
    return s;
  };
  double scale = 1.0;
  for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, X0[i].norm());
  auto apply = [&](const V& v, V& Av) {  // (I + c K) v
    const double e = 1e-7 * scale / std::max(std::sqrt(dot(v, v)), 1e-300);
    for (std::size_t i = 0; i < n; ++i) Xe[i] = X0[i] + e * v[i];
    force(Xe, Fe);
    for (std::size_t i = 0; i < n; ++i) Av[i] = v[i] - (c / e) * (Fe[i] - F0[i]);
  };
  ImplicitDragResult out;
  for (std::size_t i = 0; i < n; ++i) z[i] = dt * U[i];
  p = z;
  double zz = dot(z, z);
  const double stop = tol * tol * zz;
  for (; out.cg < max_cg && zz > stop; ++out.cg) {
    apply(p, q);
    const double pq = dot(p, q);
    if (!(pq > 0.0)) {
      out.truncated = true;
      break;
    }
    const double alpha = zz / pq;
    for (std::size_t i = 0; i < n; ++i) d[i] += alpha * p[i], z[i] -= alpha * q[i];
    const double zz1 = dot(z, z);
    for (std::size_t i = 0; i < n; ++i) p[i] = z[i] + (zz1 / zz) * p[i];
    zz = zz1;
  }
  if (out.cg == 0 && out.truncated)  // negative from the start: the explicit move
    for (std::size_t i = 0; i < n; ++i) d[i] = dt * U[i];
  X.resize(n);
  for (std::size_t i = 0; i < n; ++i) X[i] = X0[i] + d[i];
  return out;
}

}  // namespace hemosph::coupling
