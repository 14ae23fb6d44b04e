// SPDX-License-Identifier: MIT
// The rules where one key constrains another across sections (a method that needs another, a body
// that needs a method), checked once every section is read and before anything is placed. Each rule
// names the key the user should change and says what is allowed.
#include <fmt/format.h>

#include <array>

#include "app/scene/draft.hpp"
#include "fluid/pair_terms/term_set.hpp"

namespace hemosph::app::scene {
namespace {

template <int D>
using Rule = void (*)(const CaseReader&, const Draft<D>&);

template <int D>
void artificial_viscosity_needs_alpha(const CaseReader& r, const Draft<D>& d) {
  if (d.model.viscosity == fluid::ViscosityModel::artificial && d.model.artificial_alpha == 0.0)
    r.fail("methods.artificial_alpha",
           "is zero with methods.viscosity = artificial: the flow would have no viscosity at all");
}

template <int D>
void implicit_viscosity_needs(const CaseReader& r, const Draft<D>& d) {
  const auto& m = d.model;
  if (m.implicit_viscosity && m.viscosity == fluid::ViscosityModel::artificial)
    r.fail("methods.implicit_viscosity",
           "needs a laminar viscosity (methods.viscosity: morris_1997 or laminar_sps), not artificial");
  if (m.implicit_viscosity && m.integrator == fluid::IntegratorKind::verlet)
    r.fail("methods.implicit_viscosity",
           "needs methods.integrator: symplectic or isph (the Verlet scheme lags its viscous term)");
}

template <int D>
void wall_force_shape(const CaseReader& r, const Draft<D>& d) {
  const auto& m = d.model;
  if (m.lj_p2 >= m.lj_p1) r.fail("methods.lj_p2", "must be below methods.lj_p1 (the repulsive exponent)");
  if (m.lj_range > m.support_radius())
    r.fail("methods.lj_range", fmt::format("({:g} m) exceeds the kernel support {:g} m: pairs beyond it are never "
                                           "visited, so the force would be cut off there",
                                           m.lj_range, m.support_radius()));
}

// Free obstacles (Bullet rigid bodies): their own keys, and what they need of the fluid.
template <int D>
void free_obstacles_fit(const CaseReader& r, const Draft<D>& d) {
  for (std::size_t k = 0; k < r.list_size("obstacles"); ++k) {
    const std::string base = fmt::format("obstacles[{}]", k);
    if (r.choice(base + ".motion") != "free") {
      for (const char* key : {".density", ".velocity", ".acceleration"})
        if (r.has(base + key)) r.fail(base + key, "applies to a free body only (give motion: free)");
      continue;
    }
    if (!r.has(base + ".density")) r.fail(base + ".motion", "a free body needs its density (obstacles[].density)");
    const double ratio = r.quantity(base + ".density") / d.model.rho0;
    if (ratio < 0.1)
      r.fail(
          base + ".density",
          fmt::format("is {:.3g} of the fluid's density: below 0.1 the explicit fluid-body coupling is unstable (added "
                      "mass: the body's response to the fluid's force outruns the fluid's, docs/coupling.md)",
                      ratio));
    if (d.model.implicit_viscosity)
      r.fail(base + ".motion",
             "free bodies need explicit viscosity (methods.implicit_viscosity: false): the coupling "
             "ledger and the body's force are taken from the explicit pair terms");
    if (r.choice("body_force.region") != "all")
      r.fail(base + ".motion",
             "free bodies take the driving force on their volume, defined for body_force.region: all only");
  }
}

// Red blood cells: 3D bodies, explicit pair terms, and a cytoplasm that the methods can carry.
template <int D>
void cells_fit(const CaseReader& r, const Draft<D>& d) {
  if (!r.has("cells")) return;
  const auto& m = d.model;
  if (D == 2) r.fail("cells", "red blood cells are 3D bodies (Bullet soft bodies): give dimension: 3");
  const bool immersed = r.choice("cells.coupling") == "immersed_boundary";
  const bool fluid_inside = r.choice("cell.interior") == "fluid";
  if (immersed) {
    if (m.integrator != fluid::IntegratorKind::isph)
      r.fail("cells.coupling",
             "immersed_boundary is the creeping-flow coupling: it needs methods.integrator: isph (under the "
             "weakly compressible scheme the step is acoustic and the marker coupling serves: cells.coupling: "
             "markers)");
    if (!m.implicit_viscosity)
      r.fail("cells.coupling",
             "immersed_boundary needs methods.implicit_viscosity: true (its steps are far above the explicit "
             "viscous limit)");
    if (!fluid_inside)
      r.fail("cell.interior",
             "must be `fluid` with cells.coupling: immersed_boundary: the suspending fluid fills the membrane "
             "on both sides (viscosity ratio 1)");
    if (r.quantity("cell.membrane_viscosity") > 0.0)
      r.fail("cell.membrane_viscosity",
             "must be 0 with cells.coupling: immersed_boundary (the edge dashpots act on node velocities, "
             "which inertia-free nodes take from the fluid: the immersed boundary does not carry them yet)");
    return;
  }
  if (fluid_inside)
    r.fail("cell.interior",
           "`fluid` is the immersed-boundary coupling's interior: give cells.coupling: immersed_boundary, or "
           "cell.interior: empty / cytoplasm for the marker coupling");
  if (m.implicit_viscosity)
    r.fail("cells",
           "cells need explicit viscosity (methods.implicit_viscosity: false): the coupling ledger and the "
           "membrane loads are taken from the explicit pair terms");
  if (r.choice("body_force.region") != "all")
    r.fail("cells", "cells take the driving force on their volume, defined for body_force.region: all only");
  if (r.choice("cell.interior") != "cytoplasm") return;
  if (m.viscosity == fluid::ViscosityModel::artificial || m.viscosity == fluid::ViscosityModel::laminar_sps)
    r.fail("cell.interior",
           "cytoplasm needs a laminar viscosity (methods.viscosity: monaghan_2005 or morris_1997): "
           "the cytoplasm's viscosity enters through it");
  if (m.wall_model == fluid::WallModel::adami_2012)
    r.fail("cell.interior",
           "cytoplasm works with dynamic or repulsive walls: the Adami wall state would average the "
           "plasma and the cytoplasm on the membrane's markers (methods.wall_model)");
}

// Incompressible SPH (docs/isph.md): closed or periodic domains of fluid, walls, fixed, prescribed
// or free obstacles and immersed-boundary cells.
template <int D>
void isph_scope(const CaseReader& r, const Draft<D>& d) {
  const auto& m = d.model;
  if (m.integrator != fluid::IntegratorKind::isph) return;
  if (r.has("cells") && r.choice("cells.coupling") != "immersed_boundary")
    r.fail("cells.coupling",
           "must be immersed_boundary with methods.integrator: isph (inertia-free membranes; the marker "
           "coupling needs the weakly compressible scheme: methods.integrator: symplectic)");
  if (m.wall_model != fluid::WallModel::dynamic)
    r.fail("methods.wall_model",
           "must be dynamic with methods.integrator: isph (the pressure solve imposes the "
           "Adami wall pressure itself)");
  if (m.compartments) r.fail("methods.integrator", "isph does not take compartments (cytoplasm) yet");
  if (!d.geometry.vessel && !d.geometry.open_side.empty())
    r.fail("methods.integrator",
           fmt::format("isph needs a domain closed by walls or periodic sides, and {} is open (the fluid would have "
                       "a free surface, which isph does not hold yet): add a wall there, or use symplectic",
                       d.geometry.open_side));
}

// Open boundaries (docs/open_boundaries.md): the buffers act on the fluid as dynamic boundary
// particles and are converted between steps of the symplectic integrator; no bodies cross them yet.
template <int D>
void open_boundaries_scope(const CaseReader& r, const Draft<D>& d) {
  const auto& m = d.model;
  if (!m.open_boundary) return;
  if (m.wall_model != fluid::WallModel::dynamic)
    r.fail("methods.wall_model",
           "must be dynamic with open_boundaries (the buffers act on the fluid as dynamic boundary particles)");
  if (m.integrator != fluid::IntegratorKind::symplectic)
    r.fail("methods.integrator", "must be symplectic with open_boundaries (so far)");
  if (r.has("cells") && !r.has("cells.inflow"))
    r.fail("cells",
           "with open_boundaries cells come through the inlet: give cells.inflow (not cells.at or haematocrit)");
  if (r.has("cells.inflow")) {
    if (r.choice("cells.coupling") != "markers")
      r.fail("cells.coupling",
             "must be markers with cells.inflow (the immersed boundary needs isph, which has no open ends yet)");
    if (r.choice("cell.interior") != "empty")
      r.fail("cell.interior", "must be empty with cells.inflow (a new cell takes the fluid out of its interior)");
    if (r.quantity("cells.barrier_range") > 0.0)
      r.fail("cells.barrier_range", "must be 0 with cells.inflow (not measured with cells entering yet)");
    if (m.open_boundary->direction < 0.0)
      r.fail("open_boundaries.inlet.side", "must be min with cells.inflow (cells enter at x_min)");
    const auto& o = *m.open_boundary;
    if (o.mean_speed - o.oscillation_peak() < 0.0)
      r.fail("cells.inflow",
             fmt::format("cannot take a reversing inflow (the mean speed {:.4g} m/s swings by {:.4g} m/s, below "
                         "zero): cells carried back through the inlet are not handled yet",
                         o.mean_speed, o.oscillation_peak()));
  }
  for (std::size_t k = 0; k < r.list_size("obstacles"); ++k)
    if (r.choice(fmt::format("obstacles[{}].motion", k)) == "free")
      r.fail(fmt::format("obstacles[{}].motion", k),
             "open_boundaries do not take free obstacles yet (motion: fixed or prescribed)");
  // The non-reflecting outlet's level follows the last column's speed; with the flow reversing
  // through it, both reversing Womersley channels measured blew up (the sine at t = 3.3 s, a
  // four-harmonic heartbeat at 1.4 s: densities of 1.9 and 1.2 rho0 by the buffers).
  const auto& ob = *m.open_boundary;
  if (ob.non_reflecting && ob.mean_speed - ob.oscillation_peak() < 0.0)
    r.fail("open_boundaries.outlet.non_reflecting",
           fmt::format("cannot take a reversing inflow (the mean speed {:.4g} m/s swings by {:.4g} m/s, below zero): "
                       "with backflow through it the outlet's level runs away (measured on the open Womersley "
                       "channels); hold the outlet at its pressure (non_reflecting: false)",
                       ob.mean_speed, ob.oscillation_peak()));
}

// methods.pairs: once needs every pair term to have its j-side (fluid/pair_terms/term_set.hpp).
template <int D>
void pairs_once_scope(const CaseReader& r, const Draft<D>& d) {
  const auto& m = d.model;
  if (m.pairs != fluid::PairEvaluation::once || fluid::pair_terms::pairs_once_applies(m)) return;
  const char* why = m.integrator == fluid::IntegratorKind::isph ? "methods.integrator is isph"
                    : m.implicit_viscosity                      ? "the viscosity is implicit"
                    : m.track_boundary_force ? "a body is coupled through the boundary ledger (free obstacles, cells)"
                                             : "the case needs terms beyond the plain set (walls other than dynamic, a "
                                               "viscosity other than artificial or morris_1997, XSPH, solute or "
                                               "compartments)";
  r.fail("methods.pairs", fmt::format("once is not available here: {}; use auto or both", why));
}

}  // namespace

template <int D>
void check_cross_section_rules(const CaseReader& r, const Draft<D>& d) {
  constexpr std::array<Rule<D>, 8> rules{artificial_viscosity_needs_alpha<D>,
                                         implicit_viscosity_needs<D>,
                                         wall_force_shape<D>,
                                         free_obstacles_fit<D>,
                                         cells_fit<D>,
                                         isph_scope<D>,
                                         open_boundaries_scope<D>,
                                         pairs_once_scope<D>};
  for (const Rule<D> rule : rules) rule(r, d);
}

template void check_cross_section_rules<2>(const CaseReader&, const Draft<2>&);
template void check_cross_section_rules<3>(const CaseReader&, const Draft<3>&);

}  // namespace hemosph::app::scene
