// SPDX-License-Identifier: MIT
// Run-time choice of the equation of state, made once at set-up.
#pragma once
#include <variant>

#include "fluid/eos/linear.hpp"
#include "fluid/eos/tait.hpp"

namespace hemosph::fluid {

using Eos = std::variant<eos::Tait, eos::Linear>;

inline double eos_pressure(const Eos& e, double rho) {
  return std::visit([rho](const auto& m) { return m.pressure(rho); }, e);
}
inline double eos_density(const Eos& e, double p) {
  return std::visit([p](const auto& m) { return m.density(p); }, e);
}
inline double eos_sound_speed(const Eos& e, double rho) {
  return std::visit([rho](const auto& m) { return m.sound_speed(rho); }, e);
}

}  // namespace hemosph::fluid
