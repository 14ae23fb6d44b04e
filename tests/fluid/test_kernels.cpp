// SPDX-License-Identifier: MIT
// Kernels: normalisation (Eq. 2-16) in 2D and 3D by radial quadrature, derivative against finite
// differences, and the discrete consistency conditions Eq. 2-28/2-29 plus gradient consistency on a
// lattice.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "fluid/kernels/kernel.hpp"
#include "fluid/vec.hpp"

using namespace hemosph::fluid;

namespace {

// Radial integral of W over the plane/space with the composite Simpson rule on a fine grid.
template <class Shape, int D>
double integral(double h) {
  const Kernel<Shape, D> W(h);
  const int n = 200000;  // even
  const double R = W.radius(), dr = R / n;
  double s = 0.0;
  for (int k = 0; k <= n; ++k) {
    const double r = k * dr;
    const double shell = D == 2 ? 2.0 * std::numbers::pi * r : 4.0 * std::numbers::pi * r * r;
    const double weight = (k == 0 || k == n) ? 1.0 : (k % 2 ? 4.0 : 2.0);
    s += weight * shell * W.value(r);
  }
  return s * dr / 3.0;
}

template <class Shape>
void expect_normalised() {
  // Simpson's error on the piecewise polynomials is ~1e-12 here; the kinks at the spline knots
  // cost at most a few 1e-10. A wrong coefficient is off by percent.
  EXPECT_NEAR((integral<Shape, 2>(0.7)), 1.0, 1e-8) << Shape::name << " 2D";
  EXPECT_NEAR((integral<Shape, 3>(0.7)), 1.0, 1e-8) << Shape::name << " 3D";
}

template <class Shape>
void expect_derivative() {
  const Kernel<Shape, 3> W(1.0);
  for (double q = 0.05; q < Shape::support - 0.01; q += 0.0731) {
    const double e = 1e-6;
    const double fd = (W.value(q + e) - W.value(q - e)) / (2 * e);
    EXPECT_NEAR(W.derivative(q), fd, 1e-6 * std::abs(W.value(0.0))) << Shape::name << " q = " << q;
  }
}

// On a lattice of spacing dp: sum_j V_j W_ij (Eq. 2-28), sum_j V_j (x_i - x_j) W_ij (Eq. 2-29) and
// sum_j V_j (x_j - x_i) grad_i W_ij^T, which must approximate 1, 0 and the identity.
template <class Shape, int D>
void expect_lattice_consistency(double h_over_dp, double tolerance) {
  const double dp = 1.0, h = h_over_dp * dp;
  const Kernel<Shape, D> W(h);
  const int n = static_cast<int>(std::ceil(W.radius() / dp)) + 1;
  double sum_w = 0.0;
  Vec<D> first = Vec<D>::Zero();
  Mat<D> grad = Mat<D>::Zero();
  const double V = std::pow(dp, D);
  const int nz = D == 3 ? n : 0;
  for (int i = -n; i <= n; ++i)
    for (int j = -n; j <= n; ++j)
      for (int k = -nz; k <= nz; ++k) {
        Vec<D> xj;
        xj[0] = i * dp;
        xj[1] = j * dp;
        if constexpr (D == 3) xj[2] = k * dp;
        const Vec<D> r = -xj;  // x_i - x_j with x_i = 0
        const double rr = r.norm();
        if (rr >= W.radius()) continue;
        sum_w += V * W.value(rr);
        first += V * r * W.value(rr);
        grad += V * (xj * (W.gradient_factor(rr) * r).transpose());
      }
  EXPECT_NEAR(sum_w, 1.0, tolerance) << Shape::name << " " << D << "D h/dp = " << h_over_dp;
  EXPECT_LT(first.norm(), 1e-12) << Shape::name;  // exact by lattice symmetry
  const double grad_error = (grad - Mat<D>::Identity()).cwiseAbs().maxCoeff();
  EXPECT_LT(grad_error, tolerance) << Shape::name << " " << D << "D h/dp = " << h_over_dp;
  std::printf("%-12s %dD h/dp %.2f: sum V W - 1 = %+.2e, max |grad consistency - I| = %.2e\n", Shape::name, D,
              h_over_dp, sum_w - 1.0, grad_error);
}

}  // namespace

TEST(Kernels, NormalisedIn2DAnd3D) {
  expect_normalised<kernels::CubicSpline>();
  expect_normalised<kernels::Quartic>();
  expect_normalised<kernels::Quintic>();
  expect_normalised<kernels::Lucy>();
  expect_normalised<kernels::Gaussian>();
  expect_normalised<kernels::WendlandC2>();
}

TEST(Kernels, DerivativeMatchesFiniteDifference) {
  expect_derivative<kernels::CubicSpline>();
  expect_derivative<kernels::Quartic>();
  expect_derivative<kernels::Quintic>();
  expect_derivative<kernels::Lucy>();
  expect_derivative<kernels::Gaussian>();
  expect_derivative<kernels::WendlandC2>();
}

TEST(Kernels, CubicSplineEqualsBSplineFormOfEq2_22) {
  // Eq. 2-22: (2/3 - R^2 + R^3/2, (2-R)^3/6) with alpha_d = 15/(7 pi h^2) in 2D, 3/(2 pi h^3) in 3D.
  const double h = 0.37;
  const Kernel<kernels::CubicSpline, 2> W2(h);
  const Kernel<kernels::CubicSpline, 3> W3(h);
  for (double R = 0.0; R < 2.0; R += 0.013) {
    const double b = R < 1 ? 2.0 / 3.0 - R * R + 0.5 * R * R * R : std::pow(2.0 - R, 3) / 6.0;
    EXPECT_NEAR(W2.value(R * h), 15.0 / (7.0 * std::numbers::pi * h * h) * b, 1e-12 * W2.value(0));
    EXPECT_NEAR(W3.value(R * h), 3.0 / (2.0 * std::numbers::pi * h * h * h) * b, 1e-12 * W3.value(0));
  }
}

TEST(Kernels, LatticeConsistencyEq2_28And2_29) {
  // A particle sum is a quadrature of the kernel integrals, exact only as h/dp grows. The tolerances
  // are the measured lattice errors (printed) with a margin of 15-50 %: Wendland C2 at h/dp = 1.3 is
  // the worst (its gradient sum is 2.6 % short, which is why its laminar viscosity reads low, see
  // docs/validation.md); a wrong normalisation or gradient factor would be off by tens of per cent.
  expect_lattice_consistency<kernels::CubicSpline, 2>(1.3, 0.015);
  expect_lattice_consistency<kernels::CubicSpline, 3>(1.3, 0.01);
  expect_lattice_consistency<kernels::WendlandC2, 2>(1.3, 0.03);
  expect_lattice_consistency<kernels::WendlandC2, 3>(1.3, 0.025);
  expect_lattice_consistency<kernels::Quartic, 2>(1.1, 0.005);
  expect_lattice_consistency<kernels::Quartic, 3>(1.1, 0.002);
  expect_lattice_consistency<kernels::Quintic, 2>(1.0, 0.0015);
  expect_lattice_consistency<kernels::Quintic, 3>(1.0, 0.0015);
  expect_lattice_consistency<kernels::Lucy, 2>(2.6, 0.008);
  expect_lattice_consistency<kernels::Lucy, 3>(2.6, 0.015);
  expect_lattice_consistency<kernels::Gaussian, 2>(1.0, 0.006);
  expect_lattice_consistency<kernels::Gaussian, 3>(1.0, 0.01);
}

TEST(Kernels, LookupByName) {
  for (const auto& name : kernel_names()) {
    const auto k = kernel_by_name(name);
    ASSERT_TRUE(k.has_value()) << name;
    EXPECT_EQ(kernel_name(*k), name);
  }
  EXPECT_FALSE(kernel_by_name("wendland").has_value());
}
