// SPDX-License-Identifier: MIT
// A Jacobi preconditioner with a coarse correction on the constant vector e: deflation of the
// operator's near-null mode (Nicolaides 1987, "Deflation of conjugate gradients with applications
// to boundary value problems", SIAM J. Numer. Anal. 24:355-365, whose coarse space is the
// subdomains' constant vectors; here the whole domain is one subdomain). With a = e.r / e.Ae,
//   z = M^-1 r = e a + D^-1 (r - a A e),
// the constant part of the residual is solved for exactly and the diagonal smooths what is left
// (the two-level form "coarse correction, then smoother" of Tang, Nabben, Vuik & Erlangga 2009,
// J. Sci. Comput. 39:340-370).
//
// Why: the pressure Poisson equation of a domain closed by walls and periodic sides leaves the
// constant free, fixed only by a diagonal raised by a relative 1e-10 (ppe_cummins_rudman_1999.hpp).
// A right-hand side the closed domain cannot satisfy (the density relaxation asks the whole fluid
// to compress where the summation density falls short next to walls and membranes) puts 1e10 times
// the mismatch into the constant (2.3e8 Pa on the immersed-cell stenosis, against increments of
// 1e-2 Pa), which a Jacobi-preconditioned Krylov method builds up over tens of iterations; the
// coarse correction finds it in one. Measured (stenosis_75_cells_quick with immersed cells, 0.5 ms):
// 11.7 BiCGSTAB iterations a step against 48.3 with Jacobi alone, both from dp = 0.
//
// Across ranks: `apply` is the collective product, `sum` adds over the ranks (one reduction a
// preconditioning). Where e.Ae is not positive (an operator without that near-null mode and rows
// of both signs) it is plain Jacobi.
#pragma once
#include <cmath>
#include <utility>

#include <Eigen/Core>

namespace hemosph::fluid {

template <class Sum>
class ConstantModeDeflation {
 public:
  template <class Apply>
  ConstantModeDeflation(Apply&& apply, Eigen::VectorXd inv_diag, Sum& sum) : inv_diag_(std::move(inv_diag)), sum_(sum) {
    const Eigen::VectorXd e = Eigen::VectorXd::Ones(inv_diag_.size());
    apply(e, Ae_);
    double eAe = Ae_.sum();
    sum_(&eAe, 1);
    active_ = std::isfinite(eAe) && eAe > 0.0;
    inv_eAe_ = active_ ? 1.0 / eAe : 0.0;
  }
  void operator()(const Eigen::VectorXd& r, Eigen::VectorXd& z) const {
    if (!active_) {
      z = inv_diag_.cwiseProduct(r);
      return;
    }
    double er = r.sum();
    sum_(&er, 1);
    const double a = er * inv_eAe_;
    z = inv_diag_.cwiseProduct(r - a * Ae_);
    z.array() += a;
  }

 private:
  Eigen::VectorXd inv_diag_, Ae_;
  Sum& sum_;
  bool active_ = false;
  double inv_eAe_ = 0.0;
};

}  // namespace hemosph::fluid
