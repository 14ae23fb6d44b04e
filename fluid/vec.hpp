// SPDX-License-Identifier: MIT
// Fixed-size vectors for 2D and 3D particle data (Eigen, contiguous doubles, no padding).
#pragma once
#include <Eigen/Core>

namespace hemosph::fluid {

template <int D>
using Vec = Eigen::Matrix<double, D, 1>;

template <int D>
using Mat = Eigen::Matrix<double, D, D>;

}  // namespace hemosph::fluid
