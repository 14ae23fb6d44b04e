// SPDX-License-Identifier: MIT
// Inflow and outflow buffer zones of Tafuni, Dominguez, Vacondio & Crespo (2018, Comput. Methods
// Appl. Mech. Engrg. 342:604): layers of buffer particles, at least a kernel support thick, outside
// the inlet and the outlet plane of an open axis (fluid/boundary/open_boundary.hpp). The fluid sees
// them as neighbours with a velocity and a density (as dynamic boundary particles, so every pair
// term applies unchanged); they themselves move with their velocity and take the values the
// method prescribes:
//   inlet:  velocity prescribed (the profile), density extrapolated from the fluid;
//   outlet: velocity extrapolated; density from the prescribed pressure (equation of state) at the
//           plane, continued into the buffer with the fluid's density gradient along the axis.
// Extrapolated values come from the mirror image x_g of the buffer particle across its plane (the
// ghost node of Tafuni et al.): a linear fit f(x) = f_g + grad f_g . (x - x_g) to the fluid
// particles within the support of x_g, weighted by V_j W(x_g - x_j) (a moving-least-squares fit,
// Dilts 1999, exact for linear fields as the corrected interpolation of Liu & Liu 2006 that Tafuni
// et al. use), evaluated at the buffer particle: f_b = f_g + grad f_g . (x_b - x_g). Where the fit is
// singular (too few fluid particles around x_g) the Shepard mean f_g is taken with no gradient.
// Conversions (between steps, transfer()): an inlet buffer particle that crosses the inlet plane
// becomes fluid and a copy of it goes in one buffer thickness upstream (the inflow), a fluid particle
// past the outlet plane becomes an outlet buffer particle, and buffer particles past the far end of
// their zone are removed. Backflow is the mirror image: fluid flowing back into the inlet buffer
// becomes a buffer particle (the far end's then removed), an outlet buffer particle pushed into the
// domain becomes fluid and its copy goes in one buffer thickness downstream, so that neither buffer
// empties under an oscillating flow. Particle ids stay unique (OpenBoundaryLedger::next_id).
#pragma once
#include <Eigen/Dense>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <unordered_map>
#include <utility>
#include <variant>
#include <vector>

#include "fluid/boundary/open_boundary.hpp"
#include "fluid/eos/eos.hpp"
#include "fluid/kernels/kernel.hpp"
#include "fluid/model.hpp"
#include "fluid/neighbours/cell_list.hpp"
#include "fluid/parallel.hpp"
#include "fluid/particles.hpp"

namespace hemosph::fluid::buffer_zones {

// Where a particle is along the open axis.
enum class Zone { before_inlet_buffer, inlet_buffer, domain, outlet_buffer, past_outlet_buffer };

template <int D>
Zone zone_of(const OpenBoundary<D>& ob, double x) {
  if (x < ob.inlet - ob.buffer) return Zone::before_inlet_buffer;
  if (x < ob.inlet) return Zone::inlet_buffer;
  if (x < ob.outlet) return Zone::domain;
  if (x < ob.outlet + ob.buffer) return Zone::outlet_buffer;
  return Zone::past_outlet_buffer;
}

// How far particle i is past the plane it has to be converted or removed at (negative: it stays what
// it is).
template <int D>
double overshoot(const ParticleSet<D>& p, const OpenBoundary<D>& ob, std::size_t i) {
  const double x = ob.along(p.position[i]);
  const std::int32_t body = p.body[i];
  if (p.is_fluid(i)) return std::max(ob.inlet - x, x - ob.outlet);
  if (body == kInletBuffer) return std::max(x - ob.inlet, (ob.inlet - ob.buffer) - x);
  if (body == kOutletBuffer) return std::max(ob.outlet - x, x - (ob.outlet + ob.buffer));
  return -1.0;  // walls, obstacles
}

// transfer()'s second half: the rows marked dead go, and each (source, from the inlet) gets its
// copy one buffer thickness outward, with a new id, as the source's twin.
template <int D>
void remove_and_copy(ParticleSet<D>& p, const OpenBoundary<D>& ob, OpenBoundaryLedger& L, const std::vector<char>& dead,
                     std::vector<std::pair<std::uint32_t, bool>>& spawn_from) {
  const std::size_t n0 = p.n_real;
  std::vector<std::uint32_t> kept;
  kept.reserve(n0);
  for (std::size_t i = 0; i < n0; ++i)
    if (!dead[i]) kept.push_back(static_cast<std::uint32_t>(i));
  // A spawn source removed as another's twin in the same pass spawns nothing.
  std::erase_if(spawn_from, [&](const auto& s) { return dead[s.first] != 0; });
  L.removed += n0 - kept.size();
  if (kept.size() < n0) {
    // The spawn sources move down with the kept rows: find each one's new index.
    std::vector<std::uint32_t> moved(n0, 0);
    for (std::size_t k = 0; k < kept.size(); ++k) moved[kept[k]] = static_cast<std::uint32_t>(k);
    for (auto& s : spawn_from) s.first = moved[s.first];
    p.keep(kept);
  }
  for (const auto& [src, inlet] : spawn_from) {
    const std::size_t j = p.append_copy(src);
    p.kind[j] = static_cast<std::uint8_t>(Kind::boundary);
    p.body[j] = inlet ? kInletBuffer : kOutletBuffer;
    p.id[j] = L.next_id++;
    if (p.twin.active()) {
      p.twin[j] = kNoTwin;
      p.twin[src] = p.id[j];
    }
    p.position[j][ob.axis] += ob.direction * (inlet ? -ob.buffer : ob.buffer);
    if (p.position0.active()) p.position0[j] = p.position[j];
    p.velocity0[j] = p.velocity[j];
    p.density0[j] = p.density[j];
    ++L.created;
  }
}

// The conversions and removals, if some particle is past its plane by the margin (then every
// particle past its plane is converted, so that the lists are rebuilt once for all). Returns whether
// the particles changed (their lists then need a rebuild). Between steps only.
// Each copy made at a crossing is the crossing particle's twin (ParticleSet::twin): a particle that
// crosses back into the buffer it came from removes its twin if that is still a particle of the
// buffer, so that particles jittering across a plane (a near-wall flow reversing with the
// heartbeat) do not pile copies into the buffer: without it, 62 inlet buffer particles became 1900
// in one beat of the heartbeat example.
template <int D>
bool transfer(ParticleSet<D>& p, const OpenBoundary<D>& ob, OpenBoundaryLedger& L) {
  const auto n = static_cast<std::int64_t>(p.n_real);
  double worst = -1.0;
#pragma omp parallel for schedule(static) reduction(max : worst) if (parallel_light_loop(n))
  for (std::int64_t ii = 0; ii < n; ++ii) worst = std::max(worst, overshoot(p, ob, static_cast<std::size_t>(ii)));
  if (!(worst >= ob.margin) || worst < 0.0) return false;
  const std::size_t n0 = p.n_real;
  std::vector<char> dead(n0, 0);
  std::vector<std::pair<std::uint32_t, bool>> spawn_from;     // (source, from the inlet buffer)
  std::unordered_map<std::uint32_t, std::uint32_t> index_of;  // id -> index, built when first needed
  // Particle i went back into `buffer`: its twin, if still a particle of that buffer, goes.
  auto remove_twin = [&](std::size_t i, std::int32_t buffer) {
    if (!p.twin.active()) return;
    const std::uint32_t t = p.twin[i];
    p.twin[i] = kNoTwin;
    if (t == kNoTwin) return;
    if (index_of.empty())
      for (std::size_t k = 0; k < n0; ++k) index_of.emplace(p.id[k], static_cast<std::uint32_t>(k));
    const auto it = index_of.find(t);
    if (it != index_of.end() && p.body[it->second] == buffer) dead[it->second] = 1;
  };
  for (std::size_t i = 0; i < n0; ++i) {
    if (dead[i]) continue;
    const Zone z = zone_of(ob, ob.along(p.position[i]));
    const double m = p.mass[i];
    auto to_fluid = [&] {
      p.kind[i] = static_cast<std::uint8_t>(Kind::fluid);
      p.body[i] = -1;
    };
    auto to_buffer = [&](std::int32_t b) {
      p.kind[i] = static_cast<std::uint8_t>(Kind::boundary);
      p.body[i] = b;
    };
    if (p.is_fluid(i)) {
      if (z == Zone::inlet_buffer || z == Zone::before_inlet_buffer) {
        L.mass_in -= m;
        remove_twin(i, kInletBuffer);
        to_buffer(kInletBuffer);
        if (z == Zone::before_inlet_buffer) dead[i] = 1;
      } else if (z == Zone::outlet_buffer || z == Zone::past_outlet_buffer) {
        L.mass_out += m;
        ++L.left;
        remove_twin(i, kOutletBuffer);
        to_buffer(kOutletBuffer);
        if (z == Zone::past_outlet_buffer) dead[i] = 1;
      }
    } else if (p.body[i] == kInletBuffer) {
      if (z == Zone::domain || z == Zone::outlet_buffer || z == Zone::past_outlet_buffer) {
        L.mass_in += m;
        ++L.entered;
        to_fluid();
        spawn_from.emplace_back(static_cast<std::uint32_t>(i), true);  // the inflow: its copy one buffer upstream
      } else if (z == Zone::before_inlet_buffer) {
        dead[i] = 1;
      }
    } else if (p.body[i] == kOutletBuffer) {
      if (z == Zone::domain || z == Zone::inlet_buffer || z == Zone::before_inlet_buffer) {
        L.mass_out -= m;
        to_fluid();
        spawn_from.emplace_back(static_cast<std::uint32_t>(i), false);  // backflow: its copy one buffer downstream
      } else if (z == Zone::past_outlet_buffer) {
        dead[i] = 1;
      }
    }
  }
  remove_and_copy(p, ob, L, dead, spawn_from);
  ++L.transfers;
  return true;
}

// The kernel-weighted moments of the fluid around a ghost node x_g: M = sum_j w_j q_j q_j^T and
// B = sum_j w_j q_j f_j^T with q_j = (1, (x_j - x_g)/h), f_j = (rho_j, v_j), w_j = V_j W(x_g - x_j).
// M(0, 0) is the Shepard sum; M^-1 B holds the linear fit's value and gradient at x_g. lo and hi:
// the smallest and largest f_j of the fit (the limiter's range).
template <int D>
struct GhostMoments {
  Eigen::Matrix<double, D + 1, D + 1> M, B;
  Eigen::Matrix<double, D + 1, 1> lo, hi;
};

template <int D, class K>
GhostMoments<D> ghost_moments(const ParticleSet<D>& p, const CellList<D>& cells, const K& W, const Vec<D>& xg,
                              double inv_h) {
  using Col = Eigen::Matrix<double, D + 1, 1>;
  GhostMoments<D> g;
  g.M.setZero();
  g.B.setZero();
  g.lo.setConstant(std::numeric_limits<double>::infinity());
  g.hi.setConstant(-std::numeric_limits<double>::infinity());
  cells.for_each_neighbour(xg, W.radius(), [&](std::uint32_t j, const Vec<D>& r, double r2) {
    if (!p.is_fluid(j)) return;
    const double w = p.mass[j] / p.density[j] * W.value(std::sqrt(r2));
    Col q;
    q[0] = 1.0;
    q.template tail<D>() = -r * inv_h;
    Col f;
    f[0] = p.density[j];
    f.template tail<D>() = p.velocity[j];
    g.M.noalias() += w * q * q.transpose();
    g.B.noalias() += w * q * f.transpose();
    g.lo = g.lo.cwiseMin(f);
    g.hi = g.hi.cwiseMax(f);
  });
  return g;
}

// A limiter on the extrapolation (in the spirit of Barth & Jespersen 1989): a value may leave the
// range [lo, hi] of the fluid values it was fitted to by at most that range's width on either side.
// A linear field never reaches that (the buffer's farthest layer lies at most 2 buffer thicknesses,
// 1.15 support diameters, from its ghost node); a fit over a support that a body half fills does:
// a red cell's empty interior next to the ghost nodes of the outlet's far layer gave its density
// 2.1 rho0 in one step (a 10 um open capillary with cells entering, 0.8 um spacing).
template <int D>
double limited(double value, const GhostMoments<D>& g, int c) {
  const double width = g.hi[c] - g.lo[c];
  return std::clamp(value, g.lo[c] - width, g.hi[c] + width);
}

// The fit's values (density, velocity) at the buffer particle, dx = (x_b - x_g) / h from its
// ghost node: f_g + grad f_g . (x_b - x_g), limited, and the density's gradient along `axis`; the
// Shepard mean f_g with no gradient where the fit is singular (too few fluid particles around x_g).
template <int D>
Eigen::Matrix<double, D + 1, 1> fitted_at(const GhostMoments<D>& g, const Vec<D>& dx, int axis, double inv_h,
                                          double& drho_dn) {
  using Fit = Eigen::Matrix<double, D + 1, D + 1>;
  Eigen::Matrix<double, D + 1, 1> at_b, value;
  at_b[0] = 1.0;
  at_b.template tail<D>() = dx;
  drho_dn = 0.0;
  const Eigen::FullPivLU<Fit> lu(g.M);
  if (!(lu.rcond() > 1e-8)) return g.B.row(0).transpose() / g.M(0, 0);
  const Fit c = lu.solve(g.B);
  value = c.transpose() * at_b;
  for (int k = 0; k <= D; ++k) value[k] = limited(value[k], g, k);
  drho_dn = c(1 + axis, 0) * inv_h;
  return value;
}

// The buffer particles' values at time t from the fluid around their ghost nodes (the cell list of
// the present positions) and the prescriptions, the outlet held at outlet_pressure (the prescribed
// one, or the non-reflecting outlet's level: outlet_level); their pressure from the equation of
// state and their motion (position_rate) their velocity.
template <int D>
void extrapolate(ParticleSet<D>& p, const CellList<D>& cells, const OpenBoundary<D>& ob, const Model<D>& m, double t,
                 double outlet_pressure) {
  using Col = Eigen::Matrix<double, D + 1, 1>;
  const double rho_out = eos_density(m.eos, outlet_pressure);
  const auto n = static_cast<std::int64_t>(p.n_real);
  std::visit(
      [&](const auto& shape) {
        const Kernel<std::decay_t<decltype(shape)>, D> W(m.h);
        const double inv_h = 1.0 / m.h;
#pragma omp parallel for schedule(dynamic, 64) if (parallel_light_loop(n))
        for (std::int64_t ii = 0; ii < n; ++ii) {
          const auto b = static_cast<std::size_t>(ii);
          const std::int32_t body = p.body[b];
          if (p.is_fluid(b)) continue;
          // A wall particle over a buffer zone (the wall continues over them) takes its density from
          // the fluid around its ghost node too (its velocity stays the wall's). Integrated by
          // continuity, it saw the buffer's stream begin at the far end as a divergence and fell to
          // the floor, below the fluid it holds back (in the 40 um open tube: 1026-1029 against the
          // fluid's 1035 kg/m^3 by 3 ms), and near-wall fluid at the inlet went through the wall
          // after 5 ms (at R0/5 and R0/8 alike).
          const bool wall = body >= 0 && (ob.along(p.position[b]) < ob.inlet || ob.along(p.position[b]) > ob.outlet);
          if (!is_buffer(body) && !wall) continue;
          const bool inlet = wall ? ob.along(p.position[b]) < ob.inlet : body == kInletBuffer;
          const Vec<D> xb = p.position[b];
          Vec<D> xg = xb;
          const double plane = inlet ? ob.inlet : ob.outlet;
          xg[ob.axis] = 2.0 * ob.direction * plane - xb[ob.axis];
          const GhostMoments<D> g = ghost_moments(p, cells, W, xg, inv_h);
          const auto& M = g.M;
          const auto& B = g.B;
          if (wall) {
            // The Shepard mean at the ghost node: the outer wall layers' ghost nodes lie up to a
            // support away from the fluid, where a linear fit extrapolates from a few particles at
            // its edge (with it, the open tube's first step gave a wall density that was not a number).
            if (M(0, 0) > 0.0) {
              p.density[b] = B(0, 0) / M(0, 0);
              p.pressure[b] = eos_pressure(m.eos, p.density[b]);
            }
            continue;
          }
          if (inlet) {
            p.velocity[b] = ob.inlet_velocity(xb, t);
            if (p.position_rate.active()) p.position_rate[b] = p.velocity[b];
          } else {
            p.density[b] = rho_out;
            p.pressure[b] = eos_pressure(m.eos, rho_out);
          }
          if (!(M(0, 0) > 0.0)) continue;  // no fluid near the ghost node: the other values stay
          double drho_dn = 0.0;            // the fluid's density gradient along the axis at the ghost node
          const Col value = fitted_at(g, Vec<D>((xb - xg) * inv_h), ob.axis, inv_h, drho_dn);
          if (inlet) {
            p.density[b] = value[0];
            p.pressure[b] = eos_pressure(m.eos, value[0]);
          } else {
            // The prescribed pressure holds at the plane; the buffer continues the fluid's gradient
            // past it. (Held flat over the buffer, it raised the pressure at the plane by half the
            // gradient over the buffer's thickness: 4 % of the drop of the open Poiseuille case.)
            const double width = g.hi[0] - g.lo[0];  // the limiter's bound on the continued gradient
            p.density[b] = rho_out + std::clamp(drho_dn * (xb[ob.axis] - ob.direction * ob.outlet), -width, width);
            p.pressure[b] = eos_pressure(m.eos, p.density[b]);
            // Linear, as Tafuni et al.: the ghost node's value alone (zero gradient along the axis)
            // raised the outlet's pressure error in the open Poiseuille case from 4.6 % to 10 % of the drop.
            p.velocity[b] = value.template tail<D>();
            if (p.position_rate.active()) p.position_rate[b] = p.velocity[b];
          }
        }
      },
      m.kernel);
}

// The non-reflecting outlet (OpenBoundary::non_reflecting): the pressure the outlet buffer is held
// at follows the partially non-reflecting condition of Poinsot & Lele (1992, J. Comput. Phys.
// 101:104, after Rudy & Strikwerda 1980), one step of
//   d/dt (P - rho0 c0 U) = -K (P - p_out),   K = sigma c0 / L,
// with U the mean axial velocity of the fluid in the last spacing before the outlet plane: an
// acoustic wave reaching the outlet (p' = rho0 c0 u') passes, as P rises with it, while slower
// changes relax to the prescribed pressure over 1/K. Returns the new level; `speed` holds U between
// steps.
// The slab whose mean axial speed stands for the plane's (in spacings): one column. (The kernel
// support, 2.6 spacings, lagged the plane: a pulse reflected 0.26 against 0.18 with one.)
inline constexpr double kOutletSlab = 1.0;

template <int D>
double outlet_mean_speed(const ParticleSet<D>& p, const OpenBoundary<D>& ob, const Model<D>& m, double otherwise) {
  const double reach = kOutletSlab * m.dp;
  double sum = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (!p.is_fluid(i)) continue;
    const double x = ob.along(p.position[i]);
    if (x > ob.outlet - reach && x <= ob.outlet) sum += ob.along(p.velocity[i]), ++n;
  }
  return n ? sum / static_cast<double>(n) : otherwise;
}

template <int D>
double outlet_level(const ParticleSet<D>& p, const OpenBoundary<D>& ob, const Model<D>& m, double dt, double level,
                    double& speed) {
  const double U = outlet_mean_speed(p, ob, m, speed);
  const double K = ob.relaxation_sigma * m.c0 / (ob.outlet - ob.inlet);
  const double next = level + m.rho0 * m.c0 * (U - speed) - K * dt * (level - ob.outlet_pressure);
  speed = U;
  return next;
}

}  // namespace hemosph::fluid::buffer_zones
