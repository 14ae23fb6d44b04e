// SPDX-License-Identifier: MIT
// The stabilised bi-conjugate gradient method of van der Vorst (1992), "Bi-CGSTAB: a fast and
// smoothly converging variant of Bi-CG for the solution of nonsymmetric linear systems" (SIAM J.
// Sci. Stat. Comput. 13:631-644), with a preconditioner applied on the right (the form of
// Barrett et al. 1994, "Templates for the solution of linear systems", Fig. 2.10), for rows split
// between ranks: `apply` multiplies this rank's part of a vector by the operator (exchanging the
// halo's entries it needs itself, collectively), `sum` adds n doubles in place over the ranks. The
// three reductions of an iteration are what every rank decides on, so every rank takes the same
// number of iterations and stops together. Where rho = (r^, r) vanishes against |r^|^2 (the
// shadow residual orthogonal to the residual) the iteration restarts with r^ = r, as Eigen's
// BiCGSTAB does. Used by the pressure equation (pressure/ppe_cummins_rudman_1999.cpp, on one process
// too: its preconditioner is not Eigen's) and across ranks by the implicit viscosity with Adami walls
// (viscosity/implicit_morris_1997.cpp), where one process keeps Eigen's own, whose steps these are in
// the same order (bit for bit alike on one rank).
#pragma once
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

namespace hemosph::fluid {

struct BicgstabResult {
  int iterations = 0;
  double residual = 0.0;  // |b - A x| over every rank's rows
  bool converged = false;
};

// Solves A x = b from the x given until |b - A x| <= goal (an absolute norm over every rank), with
// the preconditioner precondition(r, z): z = M^-1 r, applied on the right.
template <class Apply, class Precondition, class Sum>
BicgstabResult bicgstab_van_der_vorst_1992(Apply&& apply, Precondition&& precondition, const Eigen::VectorXd& b,
                                           Eigen::VectorXd& x, double goal, int max_iterations, Sum&& sum) {
  // A vector here would compile as an indexed view of itself and precondition nothing.
  static_assert(!std::is_base_of_v<Eigen::EigenBase<std::decay_t<Precondition>>, std::decay_t<Precondition>>,
                "precondition is a callable (r, z), not the inverse diagonal");
  const Eigen::Index n = b.size();
  Eigen::VectorXd r(n), Ax(n), r_hat(n), p = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n), y(n), s(n), z(n),
                                         t(n);
  apply(x, Ax);
  r = b - Ax;
  r_hat = r;
  double sums[3] = {r.squaredNorm(), 0.0, 0.0};
  sum(sums, 1);
  double rr = sums[0], rho = rr, r_hat2 = rr;
  BicgstabResult out;
  out.residual = std::sqrt(rr);
  if (out.residual <= goal) {
    out.converged = true;
    return out;
  }
  const double eps2 = std::numeric_limits<double>::epsilon() * std::numeric_limits<double>::epsilon();
  double alpha = 1.0, omega = 1.0, rho_old = 1.0;
  while (out.iterations < max_iterations) {
    ++out.iterations;
    if (std::abs(rho) < eps2 * r_hat2) {  // restart: the shadow residual has lost r
      r_hat = r;
      rho = r_hat2 = rr;
      p.setZero();
      v.setZero();
      alpha = omega = rho_old = 1.0;
    }
    const double beta = (rho / rho_old) * (alpha / omega);
    p = r + beta * (p - omega * v);
    precondition(p, y);
    apply(y, v);
    sums[0] = r_hat.dot(v);
    sum(sums, 1);
    if (sums[0] == 0.0) break;  // breakdown: not converged
    alpha = rho / sums[0];
    s = r - alpha * v;
    precondition(s, z);
    apply(z, t);
    sums[0] = t.dot(s);
    sums[1] = t.squaredNorm();
    sum(sums, 2);
    omega = sums[1] > 0.0 ? sums[0] / sums[1] : 0.0;
    x += alpha * y + omega * z;
    r = s - omega * t;
    rho_old = rho;
    sums[0] = r.squaredNorm();
    sums[1] = r_hat.dot(r);
    sum(sums, 2);
    rr = sums[0];
    rho = sums[1];
    out.residual = std::sqrt(rr);
    if (!std::isfinite(out.residual)) break;
    if (out.residual <= goal) {
      out.converged = true;
      break;
    }
    if (omega == 0.0) break;  // stagnation
  }
  return out;
}

}  // namespace hemosph::fluid
