// SPDX-License-Identifier: MIT
// The bodies of a scene in the coupling layer: red blood cells (read before the fluid is placed,
// whose lattice points they displace), then, once the fluid is in, the walls (fixed walls,
// obstacles, matrix grains, free rigid bodies) and the cells' markers.
#include <fmt/format.h>

#include <algorithm>
#include <functional>

#include "app/free_obstacle.hpp"
#include "app/scene/draft.hpp"
#include "coupling/cell_markers.hpp"

namespace hemosph::app::scene {
namespace {

// The cells' markers join the coupling layer: the driving body force acts on each cell's volume
// as the pressure gradient it stands for (a cytoplasm- or fluid-filled cell's particles feel it
// themselves). Immersed-boundary cells join without markers and spread their forces instead.
void add_cells(Draft<3>& d, Scene<3>& S) {
  CellsInFlow& cells = *d.cells;
  const fluid::Solver<3>* solver = S.solver.get();
  const double rho0 = d.model.rho0;
  std::function<fluid::Vec<3>(double)> drive;
  if (!cells.cytoplasm && !cells.immersed)
    drive = [solver, rho0](double t) -> fluid::Vec<3> { return rho0 * solver->model().body_force.at(t); };
  auto body =
      std::make_unique<coupling::CellMarkers>("cells", std::move(cells.population), cells.time_step_safety, drive);
  if (cells.immersed) {
    // No markers: the membranes' forces enter the fluid's rates at every evaluation.
    body->immerse(S.solver->model(), S.solver->domain(), d.mu());
    coupling::CellMarkers* immersed = body.get();
    S.solver->set_immersed_forcing(
        [immersed](fluid::ParticleSet<3>& p, const fluid::CellList<3>& c) { immersed->spread(p, c); });
  }
  if (cells.barrier_range > 0.0) {
    body->set_barrier(cells.barrier_range * 1e-6, cells.barrier_strength, S.solver->model().c0, S.solver->domain());
    coupling::CellMarkers* barrier = body.get();
    S.solver->set_immersed_forcing(
        [barrier](fluid::ParticleSet<3>& p, const fluid::CellList<3>& c) { barrier->spread(p, c); });
  }
  const auto seeds = body->seeds();
  CellsPart& part = *S.cells;
  for (std::size_t c = 0; c < body->count(); ++c) part.start_x.push_back(body->cell(c).measure().centroid.x() * 1e-6);
  part.markers = body.get();
  part.body = S.coupling.add_body(std::move(body), seeds, S.solver->particles(), rho0, d.mu(), d.particle_volume());
}

template <int D>
void note_matrix(const CaseReader& r, const Draft<D>& d, Scene<D>& S) {
  const Geometry<D>& geo = d.geometry;
  if (r.has("porous_matrix")) {
    S.obstacles.grain_radius = matrix_grain_radius(r);
    S.obstacles.target_permeability = r.optional_quantity("porous_matrix.target_permeability");
    if (const auto K = S.obstacles.target_permeability)
      S.notes.push_back(
          fmt::format("porous matrix calibrated to K = {:.4g} m^2: grain radius {:.4g} m (K/d^2 = {:.4g})", *K,
                      S.obstacles.grain_radius, *K / (4.0 * S.obstacles.grain_radius * S.obstacles.grain_radius)));
  }
  if (geo.matrix_grains > 0) {
    double volume = 1.0;
    for (int a = 0; a < D; ++a) volume *= geo.domain.hi[a] - geo.domain.lo[a];
    S.notes.push_back(fmt::format("porous matrix: {} grains, solid fraction {:.4f} of the domain", geo.matrix_grains,
                                  geo.solid_volume / volume));
  }
}

}  // namespace

template <int D>
void read_bodies(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  d.free_obstacle.assign(r.list_size("obstacles"), 0);
  for (std::size_t k = 0; k < d.free_obstacle.size(); ++k)
    d.free_obstacle[k] = r.choice(fmt::format("obstacles[{}].motion", k)) == "free";
  if constexpr (D == 3) {
    if (!r.has("cells")) return;
    d.cells.emplace(read_cells(r, d.geometry, d.model.dp, S.inertia_scale));
    if (d.cells->cytoplasm) d.model.compartments = true;
    for (auto& note : d.cells->notes) S.notes.push_back(note);
    CellsPart part;
    part.modulus_scale = r.quantity("cell.modulus_scale");
    part.shear_modulus = r.quantity("cell.shear_modulus") * part.modulus_scale;
    part.inflow = d.cells->inflow;
    S.cells = part;
    Geometry<3>& geo = d.geometry;
    auto inner = geo.holds_fluid;
    const CellsInFlow* c = &*d.cells;
    geo.holds_fluid = [inner, c](const fluid::Vec<D>& x) { return inner(x) && !c->displaces(x); };
    const std::size_t before = geo.fluid_points.size();
    std::erase_if(geo.fluid_points, [c](const auto& fp) { return c->displaces(fp.position); });
    if (!c->immersed && c->population->size() > 0 && !c->inflow) {
      // The volume the fluid lacks: the lattice points the cells take beyond their own volume (an
      // empty interior) or around their membranes (cytoplasm kept). The fluid keeps clear of the
      // markers, so this is a shell the fluid at rest density cannot fill: where it is a large part
      // of the fluid it leaves voids (docs/validation.md, the Fahraeus-Lindqvist row).
      double cells_volume = 0.0;  // m^3
      for (std::size_t k = 0; k < c->population->size(); ++k)
        cells_volume += c->population->cell(k).rest().volume() * 1e-18;
      const std::size_t taken = before - geo.fluid_points.size();
      const double removed = static_cast<double>(taken) * d.particle_volume();
      const double lack = removed - (c->cytoplasm ? 0.0 : cells_volume);
      const double fluid = static_cast<double>(geo.fluid_points.size()) * d.particle_volume();
      S.notes.push_back(fmt::format(
          "cells: the fluid lattice gives up {} points ({:.4g} m^3) for cells of {:.4g} m^3{}: a shell of {:.4g} m^3 "
          "around the membranes, {:.1f} % of the fluid's volume",
          taken, removed, cells_volume, c->cytoplasm ? " (their cytoplasm kept)" : "", lack, 100.0 * lack / fluid));
    }
  }
}

template <int D>
void add_bodies(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  Geometry<D>& geo = d.geometry;
  fluid::ParticleSet<D>& p = S.solver->particles();
  S.obstacles.solid_volume = geo.solid_volume;
  S.fixed_discs = geo.fixed_discs;
  note_matrix(r, d, S);
  for (auto& w : geo.walls) {
    const std::size_t first = p.n_real;
    const int index = static_cast<int>(&w - geo.walls.data());
    const auto at = std::find(geo.obstacle_walls.begin(), geo.obstacle_walls.end(), index);
    const auto obstacle = static_cast<std::size_t>(at - geo.obstacle_walls.begin());
    const bool listed = at != geo.obstacle_walls.end() && obstacle < d.free_obstacle.size();
    const bool free = listed && d.free_obstacle[obstacle];
    const int body = free ? add_free_obstacle<D>(r, S, w, obstacle, d.model, d.mu(), d.particle_volume())
                          : S.coupling.add_wall(w, p, d.model.rho0, d.mu(), d.particle_volume());
    if (at != geo.obstacle_walls.end()) S.obstacles.bodies.push_back(body);
    if (listed) S.obstacles.listed.push_back({body, r.quantity(fmt::format("obstacles[{}].radius", obstacle)), free});
    for (std::size_t i = first; i < p.n_real; ++i) p.density[i] = d.start_density(p.position[i], true);
  }
  if constexpr (D == 3)
    if (d.cells) add_cells(d, S);
  S.layout.boundary_count = p.n_real - S.layout.fluid_count;
}

template void read_bodies<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void read_bodies<3>(const CaseReader&, Draft<3>&, Scene<3>&);
template void add_bodies<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void add_bodies<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene
