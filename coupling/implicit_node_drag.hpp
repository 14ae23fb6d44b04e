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
// Solved by Newton's method with backtracking, the Jacobian I + (dt/zeta) K (K = -dF/dX) applied
// matrix-free by differences of F, its systems by conjugate gradients (stopped at a direction of
// non-positive curvature, where compressed springs make K indefinite). The caller checks
// `converged`: a step that did not converge is not to be taken.
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include <Eigen/Core>

namespace hemosph::coupling {

struct ImplicitDragResult {
  int newton = 0;         // Newton iterations
  int cg = 0;             // conjugate-gradient iterations, all Newton steps
  double residual = 0.0;  // max node residual |G| at the end (length units of X)
  bool converged = false;
};

// force(X, F): the membrane's node forces F at positions X (same units as zeta * X / dt).
// tol: the absolute residual (length) at which the positions are accepted.
template <class Force>
ImplicitDragResult implicit_node_drag(std::vector<Eigen::Vector3d>& X, const std::vector<Eigen::Vector3d>& X0,
                                      const std::vector<Eigen::Vector3d>& U, double dt, double zeta, double tol,
                                      Force&& force, int max_newton = 8, int max_cg = 200) {
  using V = std::vector<Eigen::Vector3d>;
  const std::size_t n = X0.size();
  const double c = dt / zeta;
  V F0(n), F(n), r(n), d(n), p(n), q(n), z(n), Xe(n), Fe(n);
  force(X0, F0);
  // Newton from X0: its first step is the linear answer X0 + (I + c K)^-1 dt U, which stays close
  // for stiff modes (starting from X0 + dt U, far out on the springs' nonlinear branch, did not
  // converge at large steps) and is exact for a uniform U (K U = 0).
  X = X0;
  auto dot = [n](const V& a, const V& b) {
    double s = 0.0;
    for (std::size_t i = 0; i < n; ++i) s += a[i].dot(b[i]);
    return s;
  };
  auto max_norm = [n](const V& a) {
    double m = 0.0;
    for (std::size_t i = 0; i < n; ++i) m = std::max(m, a[i].norm());
    return m;
  };
  ImplicitDragResult out;
  for (out.newton = 0; out.newton <= max_newton; ++out.newton) {
    force(X, F);
    for (std::size_t i = 0; i < n; ++i) r[i] = X[i] - X0[i] - dt * U[i] - c * (F[i] - F0[i]);  // G(X)
    out.residual = max_norm(r);
    if (out.residual <= tol) {
      out.converged = true;
      break;
    }
    if (out.newton == max_newton) break;
    // (I + c K) d = -r, K v = -(F(X + e v) - F(X)) / e.
    double scale = 0.0;
    for (std::size_t i = 0; i < n; ++i) scale = std::max(scale, X[i].norm());
    auto apply = [&](const V& v, V& Av) {
      const double vn = std::sqrt(dot(v, v));
      const double e = 1e-7 * std::max(scale, 1.0) / std::max(vn, 1e-300);
      for (std::size_t i = 0; i < n; ++i) Xe[i] = X[i] + e * v[i];
      force(Xe, Fe);
      for (std::size_t i = 0; i < n; ++i) Av[i] = v[i] - (c / e) * (Fe[i] - F[i]);
    };
    std::fill(d.begin(), d.end(), Eigen::Vector3d::Zero());
    for (std::size_t i = 0; i < n; ++i) z[i] = -r[i];  // residual of the linear system at d = 0
    p = z;
    double zz = dot(z, z);
    const double stop = 1e-4 * zz;
    for (int k = 0; k < max_cg && zz > stop; ++k, ++out.cg) {
      apply(p, q);
      const double pq = dot(p, q);
      if (!(pq > 0.0)) break;  // non-positive curvature: keep what we have (or the steepest descent)
      const double alpha = zz / pq;
      for (std::size_t i = 0; i < n; ++i) d[i] += alpha * p[i], z[i] -= alpha * q[i];
      const double zz1 = dot(z, z);
      for (std::size_t i = 0; i < n; ++i) p[i] = z[i] + (zz1 / zz) * p[i];
      zz = zz1;
    }
    if (dot(d, d) == 0.0)
      for (std::size_t i = 0; i < n; ++i) d[i] = -r[i];
    // Backtracking: take the largest of d, d/2, d/4, ... that lowers the residual (Newton's full
    // step can overshoot where the springs' stiffness changes fast).
    const double before = out.residual;
    double step = 1.0;
    for (int halving = 0; halving < 12; ++halving, step *= 0.5) {
      for (std::size_t i = 0; i < n; ++i) Xe[i] = X[i] + step * d[i];
      force(Xe, Fe);
      double after = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        after = std::max(after, (Xe[i] - X0[i] - dt * U[i] - c * (Fe[i] - F0[i])).norm());
      if (std::isfinite(after) && after < before) break;
    }
    X = Xe;
  }
  return out;
}

}  // namespace hemosph::coupling
