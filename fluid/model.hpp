// SPDX-License-Identifier: MIT
// Everything the fluid solver needs to know about the physics and methods of a run, as plain values
// (the app fills it from a YAML case; tests fill it directly). Methods are chosen by name.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <optional>
#include <string_view>
#include <vector>

#include "fluid/boundary/open_boundary.hpp"
#include "fluid/eos/eos.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/vec.hpp"

namespace hemosph::fluid {

enum class ViscosityModel { artificial, morris_1997, laminar_sps, monaghan_2005 };
enum class DensityModel { continuity, summation };
enum class DensityDiffusion { none, molteni_colagrossi_2009, fourtakas_2019 };
enum class IntegratorKind { symplectic, verlet, isph };
enum class PairLoop { automatic, scalar, avx2, avx512 };
// How the pair loop visits pairs: both = each particle gathers over all its neighbours
// (fluid/pair_loop.hpp); once = each pair evaluated once for both particles (fluid/pairs_once_loop.hpp);
// automatic = once where the model's terms allow it (fluid/pair_terms/term_set.hpp).
enum class PairEvaluation { automatic, both, once };
enum class WallModel { dynamic, adami_2012, lennard_jones, monaghan_repulsive };

// Walls whose particles are in the kernel sums (continuity, pressure, viscosity, the density
// summation, the probes' wall layers): dynamic boundaries and Adami's. Repulsive walls (Lennard-
// Jones, Monaghan) act only through their wall force.
inline bool kernel_walls(WallModel w) { return w == WallModel::dynamic || w == WallModel::adami_2012; }

// Name tables: the YAML names (and what they mean) for each choice.
template <class E>
struct NamedChoice {
  E value;
  std::string_view name;
  std::string_view meaning;
};
inline constexpr std::array<NamedChoice<ViscosityModel>, 4> kViscosityModels{{
    {ViscosityModel::artificial, "artificial", "Monaghan (1992) artificial viscosity, Eq. 3-9 (coefficient alpha)"},
    {ViscosityModel::morris_1997, "morris_1997", "laminar viscosity of Morris, Fox & Zhu (1997), Eq. 3-11"},
    {ViscosityModel::laminar_sps, "laminar_sps",
     "Eq. 3-11 plus the sub-particle-scale stress of Dalrymple & Rogers (2006), Eq. 3-13/3-14"},
    {ViscosityModel::monaghan_2005, "monaghan_2005",
     "laminar viscosity in the central form (Monaghan 2005): conserves angular momentum, needed for torques on free "
     "bodies"},
}};
inline constexpr std::array<NamedChoice<DensityModel>, 2> kDensityModels{{
    {DensityModel::continuity, "continuity", "continuity equation, Eq. 2-43"},
    {DensityModel::summation, "summation", "kernel summation, Eq. 2-38"},
}};
inline constexpr std::array<NamedChoice<DensityDiffusion>, 3> kDensityDiffusions{{
    {DensityDiffusion::none, "none", "no density diffusion"},
    {DensityDiffusion::molteni_colagrossi_2009, "molteni_colagrossi_2009",
     "delta-SPH term of Molteni & Colagrossi (2009)"},
    {DensityDiffusion::fourtakas_2019, "fourtakas_2019",
     "Molteni-Colagrossi with the hydrostatic part removed, Fourtakas et al. (2019)"},
}};
inline constexpr std::array<NamedChoice<WallModel>, 4> kWallModels{{
    {WallModel::dynamic, "dynamic",
     "dynamic boundary particles: density by continuity, pressure by EOS (section 4.5.2)"},
    {WallModel::adami_2012, "adami_2012",
     "pressure and no-slip velocity extrapolated from the fluid, Adami et al. (2012)"},
    {WallModel::lennard_jones, "lennard_jones",
     "Lennard-Jones repulsion of the first wall layer, Eq. 4-18 (Monaghan 1994)"},
    {WallModel::monaghan_repulsive, "monaghan_repulsive",
     "repulsive function of the first wall layer, Eq. 4-19..4-21 (Monaghan & Kos 1999)"},
}};
inline constexpr std::array<NamedChoice<IntegratorKind>, 3> kIntegrators{{
    {IntegratorKind::symplectic, "symplectic", "symplectic predictor-corrector, Eq. 4-7/4-8"},
    {IntegratorKind::verlet, "verlet", "Verlet with a periodic Euler step, Eq. 4-6"},
    {IntegratorKind::isph, "isph",
     "incompressible SPH by projection (Cummins & Rudman 1999, Shao & Lo 2003): a pressure Poisson equation per "
     "step, no sound speed and no acoustic step limit"},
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

// Driving body force per unit mass (DESIGN.md section 4): either
//   f(t) = mean + amplitude sin(2 pi t / period + phase),
// or a tabulated waveform over one period, f(t) = direction * value(t mod period), linear between
// the tabulated points and wrapping around; applied to all fluid or only to the fluid in an inlet slab
// start <= x_axis < start + thickness (dissertation section 4.1 item 4), periodic along that axis.
template <int D>
struct Forcing {
  Vec<D> mean = Vec<D>::Zero();
  Vec<D> amplitude = Vec<D>::Zero();
  double period = 0.8;                          // s, one heartbeat
  double phase = 0.0;                           // rad
  std::vector<double> table_time, table_value;  // one period, times ascending in [0, period)
  Vec<D> direction = Vec<D>::Unit(0);
  double scale = 1.0;  // set by a flow-rate controller; multiplies f(t)
  bool slab = false;
  int slab_axis = 0;
  double slab_start = 0.0, slab_thickness = 0.0, slab_wrap = 0.0;  // slab_wrap: the periodic length

  bool tabulated() const { return !table_time.empty(); }
  bool periodic() const { return tabulated() || amplitude.squaredNorm() > 0.0; }
  Vec<D> at(double t) const { return scale * shape(t); }
  // f(t) before the controller's scale.
  Vec<D> shape(double t) const {
    if (tabulated()) return direction * table(t);
    if (!periodic()) return mean;
    return mean + amplitude * std::sin(2.0 * std::numbers::pi * t / period + phase);
  }
  // The mean of the shape over a period, along x.
  double shape_mean_x() const {
    if (!tabulated()) return mean[0];
    double sum = 0.0;
    const int n = 1000;
    for (int k = 0; k < n; ++k) sum += shape((k + 0.5) * period / n)[0];
    return sum / n;
  }
  // The largest |f(t)| over a period.
  double peak_magnitude() const {
    if (!tabulated()) return scale * (mean.norm() + amplitude.norm());
    double m = 0.0;
    for (double v : table_value) m = std::max(m, std::abs(v));
    return scale * m;
  }
  bool applies(const Vec<D>& x) const {
    if (!slab) return true;
    double u = x[slab_axis] - slab_start;
    if (slab_wrap > 0.0) u -= slab_wrap * std::floor(u / slab_wrap);
    return u >= 0.0 && u < slab_thickness;
  }

 private:
  double table(double t) const {
    const double u = t - period * std::floor(t / period);
    const std::size_t n = table_time.size();
    if (n == 1) return table_value[0];
    // The bracketing pair (a, b), wrapping from the last point to the first of the next period.
    std::size_t a = n - 1, b = 0;
    double ta = table_time[n - 1] - period, tb = table_time[0];
    for (std::size_t k = 0; k < n && table_time[k] <= u; ++k) {
      a = k;
      b = (k + 1) % n;
      ta = table_time[k];
      tb = k + 1 < n ? table_time[k + 1] : table_time[0] + period;
    }
    const double w = tb > ta ? (u - ta) / (tb - ta) : 0.0;
    return table_value[a] + w * (table_value[b] - table_value[a]);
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
  double sps_smagorinsky = 0.12;  // C_s, Dalrymple & Rogers 2006
  double sps_blin = 0.0066;       // C_I, Dalrymple & Rogers 2006
  // Cap of the no-slip factor beta = 1 + d_wall/d_fluid. Morris et al. (1997) quote 1.5, which
  // already clips the first wall layer seen from the first fluid layer (beta = 2 on a lattice) and
  // leaves a slip of several per cent; 10 only clips fluid closer than a tenth of a layer's depth.
  double noslip_beta_max = 10.0;
  double viscosity_eta2 = 0.001;  // eta^2 / h^2 of Eq. 3-11 (0.01 there; see morris_1997.hpp)
  // The laminar term backward-Euler in time (viscosity/implicit_morris_1997.hpp): no viscous step
  // limit. Krylov tolerance relative to the right-hand side, and the iteration cap (then a blow-up).
  bool implicit_viscosity = false;
  double implicit_tolerance = 1e-8;
  int implicit_max_iterations = 2000;
  // Incompressible SPH (IntegratorKind::isph, pressure/ppe_cummins_rudman_1999.hpp): the pressure
  // solve's relative residual and iteration cap, and the advection limit dt <= cfl_advection h / |v|max.
  double pressure_tolerance = 1e-6;
  int pressure_max_iterations = 2000;
  // Density relaxation of the pressure equation's source: the divergence asked of the projected
  // velocity is gamma (rho_sum / rho0 - 1) / dt instead of zero, so that particles clumped past rho0
  // spread again over about dt / gamma (0: divergence-free only).
  double pressure_density_relaxation = 0.0;
  double cfl_advection = 0.25;

  DensityModel density = DensityModel::continuity;
  DensityDiffusion diffusion = DensityDiffusion::none;
  double delta = 0.1;
  double xsph_epsilon = 0.0;
  bool shifting = false;  // Lind et al. (2012), Eq. 4-9..4-17
  double shifting_A = 2.0;
  bool shifting_free_surface = true;
  bool concentration = false;         // compute C_i = sum_j V_j W_ij (diagnostics: voids)
  bool solute = false;                // carry a solute concentration (fluid/solute_diffusion.hpp)
  bool track_boundary_force = false;  // store each fluid particle's acceleration from boundary pairs (ledger)
  bool compartments = false;          // fluid pairs of different ParticleSet::compartment do not interact (cytoplasm)
  // Hold the walls' surface geometry (ParticleSet::wall_normal, wall_distance) for readers other
  // than the physics (wall probes, validation monitors); the terms that use it hold it themselves.
  bool wall_geometry = false;
  // Darcy-Brinkman porous medium (fluid/darcy_brinkman.hpp): drag -nu/K v on fluid inside the box.
  double inverse_permeability = 0.0;  // 1/K, 1/m^2; 0 = none
  Vec<D> porous_lo = Vec<D>::Constant(-std::numeric_limits<double>::infinity());
  Vec<D> porous_hi = Vec<D>::Constant(std::numeric_limits<double>::infinity());
  double solute_diffusivity = 0.0;     // its molecular diffusivity D, m^2/s
  bool clamp_boundary_density = true;  // boundary density >= rho0 - slack, stops walls sucking fluid in
  // How far below rho0 the floor lies (kg/m^3): 0, except where the flow itself needs the walls under
  // tension (open boundaries with backflow: app/scene/sound_speed.cpp).
  double boundary_density_slack = 0.0;
  WallModel wall_model = WallModel::dynamic;
  double lj_strength = 0.0;  // D of the Lennard-Jones walls, m^2/s^2
  double lj_p1 = 12.0, lj_p2 = 4.0;
  double lj_range = 0.0;                // r0 of Eq. 4-18 / Eq. 3-7 (the force acts inside it), m; default dp
  double repulsive_coefficient = 0.02;  // Monaghan's beta = 0.02 c0^2 / y

  Vec<D> gravity = Vec<D>::Zero();  // conservative part, balanced by hydrostatic pressure
  Forcing<D> body_force;            // driving part (pressure-gradient substitute, pulsatile)

  // An open axis with an inlet and an outlet buffer zone (fluid/boundary/buffer_zones_tafuni_2018.hpp).
  std::optional<OpenBoundary<D>> open_boundary;

  IntegratorKind integrator = IntegratorKind::symplectic;
  int verlet_reset_steps = 40;
  double cfl_acoustic = 0.4;                                  // lambda_1, Eq. 4-4
  double cfl_force = 0.25;                                    // lambda_2, Eq. 4-4
  double cfl_viscous = 0.125;                                 // Morris et al. 1997: dt <= 0.125 h^2 / nu
  double max_step = std::numeric_limits<double>::infinity();  // a user's cap on dt, s

  // Skin of the neighbour lists (fluid/neighbours/verlet_list.hpp) as a fraction of the kernel
  // support: lists hold the particles within (1 + skin) of the support and are rebuilt when a
  // particle has moved half the skin. 0 rebuilds them at every evaluation.
  double neighbour_skin = 0.1;

  // The pair loop's instruction set (fluid/vector_pair_loop.hpp): automatic takes the widest vector
  // loop the CPU runs for the term sets it covers; scalar is the reference loop on every CPU.
  PairLoop pair_loop = PairLoop::automatic;
  PairEvaluation pairs = PairEvaluation::automatic;

  double support_radius() const { return kernel_support(kernel) * h; }
  // Gravity plus the driving force where it applies (everywhere unless an inlet slab is set).
  Vec<D> body_acceleration(double t) const { return gravity + body_force.at(t); }
};

}  // namespace hemosph::fluid
