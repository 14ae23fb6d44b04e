// SPDX-License-Identifier: MIT
// A smoothing kernel W(r, h) = alpha_d w(r/h) in D dimensions built from one of the dimensionless
// shapes in this folder, and the run-time choice among them (made once at set-up, then a template).
#pragma once
#include <cmath>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <variant>

#include <vector>
#include "fluid/vec.hpp"

#include "fluid/kernels/cubic_spline.hpp"
#include "fluid/kernels/gaussian.hpp"
#include "fluid/kernels/lucy.hpp"
#include "fluid/kernels/quartic.hpp"
#include "fluid/kernels/quintic.hpp"
#include "fluid/kernels/wendland_c2.hpp"

namespace hemosph::fluid {

template <class Shape, int D>
class Kernel {
 public:
  explicit Kernel(double h)
      : h_(h), inv_h_(1.0 / h), radius_(Shape::support * h), norm_(Shape::sigma(D) / std::pow(h, D)) {}

  double h() const { return h_; }
  double radius() const { return radius_; }  // support radius k h
  double value(double r) const { return value_of(r); }
  template <class R>
  requires(!std::is_arithmetic_v<R>) R value(const R& r)
  const {  // a batch of the vector pair loop (fluid/lanes.hpp)
    return value_of(r);
  }
  double derivative(double r) const { return norm_ * inv_h_ * Shape::dw(r * inv_h_); }  // dW/dr
  // grad_i W_ij = gradient_factor(r) * (x_i - x_j) = (dW/dr / r) (x_i - x_j). Shapes that can give
  // dw/dq / q without a division (Wendland, cubic, Lucy, Gaussian) provide dw_over_q.
  double gradient_factor(double r) const { return gradient_factor_of(r); }
  template <class R>
  requires(!std::is_arithmetic_v<R>) R gradient_factor(const R& r)
  const {  // a batch of the vector pair loop (fluid/lanes.hpp)
    return gradient_factor_of(r);
  }

 private:
  // R: double, or a batch (select is then xsimd's).
  template <class R>
  R value_of(const R& r) const {
    return norm_ * Shape::w(r * inv_h_);
  }
  template <class R>
  R gradient_factor_of(const R& r) const {
    const R q = r * inv_h_;
    if constexpr (requires { Shape::dw_over_q(q); }) {
      return norm_ * inv_h_ * inv_h_ * Shape::dw_over_q(q);
    } else {
      return select(q > 0.0, norm_ * inv_h_ * inv_h_ * Shape::dw(q) / q, R(0.0));
    }
  }

  double h_, inv_h_, radius_, norm_;
};

using KernelShape = std::variant<kernels::CubicSpline, kernels::Quartic, kernels::Quintic, kernels::Lucy,
                                 kernels::Gaussian, kernels::WendlandC2>;

inline std::optional<KernelShape> kernel_by_name(std::string_view name) {
  std::optional<KernelShape> found;
  auto try_one = [&](auto shape) {
    if (name == decltype(shape)::name) found = shape;
  };
  std::apply([&](auto... s) { (try_one(s), ...); },
             std::tuple<kernels::CubicSpline, kernels::Quartic, kernels::Quintic, kernels::Lucy, kernels::Gaussian,
                        kernels::WendlandC2>{});
  return found;
}

inline std::vector<std::string> kernel_names() {
  return {kernels::CubicSpline::name, kernels::Quartic::name,  kernels::Quintic::name,
          kernels::Lucy::name,        kernels::Gaussian::name, kernels::WendlandC2::name};
}

inline double kernel_support(const KernelShape& shape) {
  return std::visit([](auto s) { return decltype(s)::support; }, shape);
}

inline std::string kernel_name(const KernelShape& shape) {
  return std::visit([](auto s) { return std::string(decltype(s)::name); }, shape);
}

}  // namespace hemosph::fluid
