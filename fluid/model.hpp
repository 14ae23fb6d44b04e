// SPDX-License-Identifier: MIT
// Everything the fluid solver needs to know about the physics and methods of a run, as plain values
// (the app fills it from a YAML case; tests fill it directly). Methods are chosen by name.
#pragma once
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string_view>

#include "fluid/eos/eos.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/vec.hpp"

namespace hemosph::fluid {

enum class ViscosityModel { artificial, morris_1997, laminar_sps };
enum class DensityModel { continuity, summation };
enum class DensityDiffusion { none, molteni_colagrossi_2009, fourtakas_2019 };
enum class IntegratorKind { symplectic, verlet };

// Name tables: the YAML names (and what they mean) for each choice.
template <class E>
struct NamedChoice {
  E value;
  std::string_view name;
  std::string_view meaning;
};
inline constexpr std::array<NamedChoice<ViscosityModel>, 3> kViscosityModels{{
    {ViscosityModel::artificial, "artificial", "Monaghan (1992) artificial viscosity, Eq. 3-9 (coefficient alpha)"},
    {ViscosityModel::morris_1997, "morris_1997", "laminar viscosity of Morris, Fox & Zhu (1997), Eq. 3-11"},
    {ViscosityModel::laminar_sps, "laminar_sps",
     "Eq. 3-11 plus the sub-particle-scale stress of Dalrymple & Rogers (2006), Eq. 3-13/3-14"},
}};
inline constexpr std::array<NamedChoice<DensityModel>, 2> kDensityModels{{
    {DensityModel::continuity, "continuity", "continuity equation, Eq. 2-43"},
    {DensityModel::summation, "summation", "kernel summation, Eq. 2-38"},
}};
inline constexpr std::array<NamedChoice<DensityDiffusion>, 3> kDensityDiffusions{{
    {DensityDiffusion::none, "none", "no density diffusion"},
    {DensityDiffusion::molteni_colagrossi_2009, "molteni_colagrossi_2009", "delta-SPH term of Molteni & Colagrossi (2009)"},
    {DensityDiffusion::fourtakas_2019, "fourtakas_2019",
     "Molteni-Colagrossi with the hydrostatic part removed, Fourtakas et al. (2019)"},
}};
inline constexpr std::array<NamedChoice<IntegratorKind>, 2> kIntegrators{{
    {IntegratorKind::symplectic, "symplectic", "symplectic predictor-corrector, Eq. 4-7/4-8"},
    {IntegratorKind::verlet, "verlet", "Verlet with a periodic Euler step, Eq. 4-6"},
}};

template <class Table>
auto choice_by_name(const Table& table, std::string_view name) -> std::optional<decltype(table[0].value)> {
  for (const auto& c : table)
    if (c.name == name) return c.value;
  return std::nullopt;
}
template <class Table, class E>
std::string_view choice_name(const Table& table, E value) {
  for (const auto& c : table)
    if (c.value == value) return c.name;
  return "?";
}

// Body force per unit mass f(t) = mean + amplitude sin(2 pi t / period + phase) (DESIGN.md section 4).
template <int D>
struct Forcing {
  Vec<D> mean = Vec<D>::Zero();
  Vec<D> amplitude = Vec<D>::Zero();
  double period = 0.8;  // s, one heartbeat
  double phase = 0.0;   // rad
  bool periodic() const { return amplitude.squaredNorm() > 0.0; }
  Vec<D> at(double t) const {
    if (!periodic()) return mean;
    return mean + amplitude * std::sin(2.0 * std::numbers::pi * t / period + phase);
  }
};

template <int D>
struct Model {
  KernelShape kernel = kernels::WendlandC2{};
  double dp = 1.0;  // particle spacing, m
  double h = 1.3;   // smoothing length, m
  double rho0 = 1000.0;
  double c0 = 10.0;
  Eos eos = eos::Tait{};

  ViscosityModel viscosity = ViscosityModel::morris_1997;
  double artificial_alpha = 0.01;
  double sps_smagorinsky = 0.12;   // C_s, Dalrymple & Rogers 2006
  double sps_blin = 0.0066;        // C_I, Dalrymple & Rogers 2006
  // Cap of the no-slip factor beta = 1 + d_wall/d_fluid. Morris et al. (1997) quote 1.5, which
  // already clips the first wall layer seen from the first fluid layer (beta = 2 on a lattice) and
  // leaves a slip of several per cent; 10 only clips fluid closer than a tenth of a layer's depth.
  double noslip_beta_max = 10.0;
  double viscosity_eta2 = 0.001;   // eta^2 / h^2 of Eq. 3-11 (0.01 there; see morris_1997.hpp)

  DensityModel density = DensityModel::continuity;
  DensityDiffusion diffusion = DensityDiffusion::none;
  double delta = 0.1;
  double xsph_epsilon = 0.0;
  bool clamp_boundary_density = true;  // boundary density >= rho0, stops walls sucking fluid in

  Vec<D> gravity = Vec<D>::Zero();  // conservative part, balanced by hydrostatic pressure
  Forcing<D> body_force;            // driving part (pressure-gradient substitute, pulsatile)

  IntegratorKind integrator = IntegratorKind::symplectic;
  int verlet_reset_steps = 40;
  double cfl_acoustic = 0.4;   // lambda_1, Eq. 4-4
  double cfl_force = 0.25;     // lambda_2, Eq. 4-4
  double cfl_viscous = 0.125;  // Morris et al. 1997: dt <= 0.125 h^2 / nu

  double support_radius() const { return kernel_support(kernel) * h; }
  Vec<D> body_acceleration(double t) const { return gravity + body_force.at(t); }
};

}  // namespace hemosph::fluid
