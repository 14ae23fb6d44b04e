// SPDX-License-Identifier: MIT
#include "app/cells/cells_in_flow.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <functional>

#include "app/case/vectors.hpp"
#include "app/cells/cell_model.hpp"
#include "bodies/cells/closest_point_on_triangle.hpp"
#include "bodies/cells/growth_packing.hpp"

namespace hemosph::app {
namespace {

constexpr double kUm = 1e-6;

// The rotation that takes the resting disc's symmetry axis (z) onto `axis`.
Eigen::Matrix3d orientation(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis.normalized()).toRotationMatrix();
}

}  // namespace

namespace {

// x (m) in um, shifted by whole periods along x to the image nearest cell c's box.
Eigen::Vector3d near_image(const CellsInFlow& f, std::size_t c, const Eigen::Vector3d& x_m) {
  Eigen::Vector3d x = x_m / kUm;
  if (f.period_x > 0.0) x.x() -= f.period_x * std::round((x.x() - 0.5 * (f.lo[c].x() + f.hi[c].x())) / f.period_x);
  return x;
}

bool in_box(const CellsInFlow& f, std::size_t c, const Eigen::Vector3d& x) {
  return !((x.array() < f.lo[c].array()).any() || (x.array() > f.hi[c].array()).any());
}

}  // namespace

int CellsInFlow::inside(const Eigen::Vector3d& x_m) const {
  for (std::size_t c = 0; c < vertices.size(); ++c) {
    const Eigen::Vector3d x = near_image(*this, c, x_m);
    if (in_box(*this, c, x) && bodies::winding_number(vertices[c], population->cell(c).rest(), x) > 0.5)
      return static_cast<int>(c);
  }
  return -1;
}

std::size_t CellsInFlow::tag_cytoplasm(fluid::ParticleSet<3>& p) const {
  std::size_t tagged = 0;
  for (std::size_t i = 0; i < p.n_real; ++i) {
    if (!p.is_fluid(i)) continue;
    const int c = inside(p.position[i]);
    if (c < 0) continue;
    p.compartment[i] = static_cast<std::uint32_t>(c + 1);
    if (p.viscosity.active()) p.viscosity[i] = cytoplasm_viscosity;  // an artificial viscosity takes none
    ++tagged;
  }
  return tagged;
}

bool CellsInFlow::displaces(const Eigen::Vector3d& x_m) const {
  if (immersed) return false;
  const auto& triangles = population->cell(0).rest().triangles;
  for (std::size_t c = 0; c < vertices.size(); ++c) {
    const Eigen::Vector3d x = near_image(*this, c, x_m);
    if (!in_box(*this, c, x)) continue;
    const auto& v = vertices[c];
    for (const auto& q : v)
      if ((q - x).squaredNorm() < vertex_clearance * vertex_clearance) return true;
    if (surface_clearance > 0.0)  // a barrier: within its clearance of a triangle
      for (const auto& t : triangles) {
        const auto tp = bodies::closest_point_on_triangle(
            x, v[static_cast<std::size_t>(t[0])], v[static_cast<std::size_t>(t[1])], v[static_cast<std::size_t>(t[2])]);
        if ((tp.point - x).squaredNorm() < surface_clearance * surface_clearance) return true;
      }
  }
  return !cytoplasm && inside(x_m) >= 0;
}

namespace {

// Cells placed by hand (cells.at): inside the fluid, clear of the vessel wall and of the
// non-periodic sides of the domain (um).
std::vector<bodies::CellPlacement> listed_placements(const CaseReader& r, const bodies::MembraneMesh& mesh,
                                                     const std::optional<bodies::CylinderWall>& wall,
                                                     const fluid::Domain<3>& dom, double gap) {
  std::vector<bodies::CellPlacement> placements;
  for (std::size_t k = 0; k < r.list_size("cells.at"); ++k) {
    const std::string base = fmt::format("cells.at[{}]", k);
    bodies::CellPlacement pl;
    const auto c = r.vector(base + ".center");
    pl.centre = Eigen::Vector3d(c[0], c[1], c[2]) / kUm;
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    if (auto a = r.optional_vector(base + ".axis")) axis = Eigen::Vector3d((*a)[0], (*a)[1], (*a)[2]);
    if (!(axis.norm() > 0.0)) r.fail(base + ".axis", "must not be the zero vector");
    pl.rotation = orientation(axis);
    for (const auto& v0 : mesh.vertices) {
      const Eigen::Vector3d x = pl.rotation * v0 + pl.centre;
      if (wall && std::hypot(x.y(), x.z()) > wall->at(x.x()) - gap)
        r.fail(base + ".center",
               fmt::format("puts the cell within cells.gap = {:g} m of the vessel wall (or through it) at "
                           "x = {:.4g} m: move it toward the axis",
                           gap * kUm, x.x() * kUm));
      for (int a = 1; a < 3; ++a)  // cells cross a periodic boundary along x only (contact by minimum image there)
        if (dom.periodic[static_cast<std::size_t>(a)] && (x[a] * kUm < dom.lo[a] || x[a] * kUm > dom.hi[a]))
          r.fail(base + ".center",
                 fmt::format("puts the cell across the periodic boundary along {}: cells may straddle "
                             "a periodic boundary along x only; move it inside",
                             "xyz"[a]));
      for (int a = 0; a < 3; ++a)
        if (!dom.periodic[static_cast<std::size_t>(a)] &&
            (x[a] * kUm < dom.lo[a] + gap * kUm || x[a] * kUm > dom.hi[a] - gap * kUm))
          r.fail(base + ".center",
                 fmt::format("puts the cell outside the domain (or within cells.gap of its side) along {}", "xyz"[a]));
    }
    placements.push_back(pl);
  }
  return placements;
}

// The vessel's radius profile in um (none for a straight tube).
std::function<double(double)> radius_profile_um(const bodies::VesselProfile& v) {
  if (!(v.s0 > 0.0)) return {};
  return [v](double x_um) { return v.R(x_um * kUm) / kUm; };
}

// Cells packed at random into the vessel's lumen at a haematocrit (cells.haematocrit), by growth
// from shrunk cells (cells.packing: growth, bodies/cells/growth_packing.hpp) or by random sequential
// addition of full-size cells (random_addition).
std::vector<bodies::CellPlacement> packed_placements(const CaseReader& r, const Geometry<3>& geo,
                                                     const bodies::MembraneMesh& mesh,
                                                     const bodies::MembraneModel& model, double gap,
                                                     std::vector<std::string>& notes) {
  if (!geo.vessel)
    r.fail("cells.haematocrit", "places cells in a vessel's lumen: it needs a `vessel` (give cells.at otherwise)");
  bodies::Lumen lumen;
  lumen.x0 = geo.domain.lo[0] / kUm;
  lumen.length = geo.vessel->length / kUm;
  lumen.radius = geo.vessel->radius / kUm;
  if (auto profile = radius_profile_um(*geo.vessel)) lumen.radius_at = profile;
  const double ht = r.quantity("cells.haematocrit");
  const auto seed = static_cast<unsigned>(r.integer("cells.seed"));
  const bool growth = r.choice("cells.packing") == "growth";
  const long needed = std::lround(ht * lumen.volume() / mesh.volume());
  if (needed < 1)
    r.fail("cells.haematocrit", fmt::format("= {:g} is less than one cell ({:.3g} um^3) in the lumen ({:.4g} um^3)", ht,
                                            mesh.volume(), lumen.volume()));
  if (needed > r.integer("cells.max_count"))
    r.fail("cells.haematocrit",
           fmt::format("= {:g} needs {} cells in the lumen ({:.4g} um^3), more than cells.max_count = {} (raise it if "
                       "that many are meant)",
                       ht, needed, lumen.volume(), r.integer("cells.max_count")));
  bodies::PlacementResult placed;
  std::string how;
  if (growth) {
    bodies::GrowthPacking o;
    o.gap = gap;
    o.periodic_x = geo.domain.periodic[0];
    o.membranes = &model;
    const auto grown = bodies::pack_cells_by_growth(mesh, lumen, ht, seed, o);
    placed = grown.placement;
    how = fmt::format("grown from {:g} of their size in {} steps ({} relaxation sweeps)", o.start_scale, grown.stages,
                      grown.sweeps);
    if (grown.inflation_steps > 0 && placed.error.empty())
      how += fmt::format(
          ", jammed at {:.3g} and inflated by their membranes in {} steps (area within {:.2g} %, "
          "volume within {:.2g} %)",
          grown.jam_scale, grown.inflation_steps, 100.0 * grown.area_error, 100.0 * grown.volume_error);
  } else {
    placed = bodies::place_cells(mesh, lumen, ht, seed, gap);
    how = "by random sequential addition";
  }
  if (!placed.error.empty()) r.fail("cells.haematocrit", placed.error);
  notes.push_back(
      fmt::format("cells: {} placed at random (seed {}) in the lumen ({:.4g} um^3), {}: haematocrit {:.3f} "
                  "({:.3f} asked)",
                  placed.cells.size(), seed, lumen.volume(), how, placed.haematocrit, ht));
  return placed.cells;
}

// The longest membrane edge (um); refused over 1.5 particle spacings, where fluid leaks between the
// markers.
double checked_membrane_edge(const CaseReader& r, const bodies::MembraneMesh& mesh, double dp) {
  double edge = 0.0;
  for (const auto& t : mesh.triangles)
    for (int e = 0; e < 3; ++e) edge = std::max(edge, (mesh.vertices[t[e]] - mesh.vertices[t[(e + 1) % 3]]).norm());
  if (edge * kUm > 1.5 * dp)
    r.fail("cell.vertices",
           fmt::format("gives membrane edges up to {:.3g} um, over 1.5 particle spacings ({:.3g} um): fluid "
                       "leaks between the markers (measured at 1.9 spacings, docs/coupling.md); use more "
                       "vertices or a coarser spacing",
                       edge, 1.5 * dp / kUm));
  return edge;
}

// cells.inflow: the reservoir packed at the discharge haematocrit in a periodic tube of the
// vessel's narrowest radius over its first cell diameter, and the pool parked past the outlet
// buffer (app/cells/cell_inflow.hpp).
std::shared_ptr<CellInflowPlan> inflow_plan(const CaseReader& r, const Geometry<3>& geo,
                                            const bodies::MembraneMesh& mesh, const bodies::MembraneModel& model,
                                            double gap, double dp, std::vector<std::string>& notes) {
  if (!geo.vessel || geo.open_axis != 0)
    r.fail("cells.inflow", "brings cells in through an inlet: it needs a vessel with open_boundaries");
  if (r.list_size("cells.at") > 0 || r.has("cells.haematocrit"))
    r.fail("cells.inflow",
           "fills the vessel from its inlet: leave out cells.at and cells.haematocrit (the vessel starts without "
           "cells)");
  auto plan = std::make_shared<CellInflowPlan>();
  plan->discharge_haematocrit = r.quantity("cells.inflow.discharge_haematocrit");
  plan->seed = static_cast<unsigned>(r.integer("cells.inflow.seed"));
  plan->gap = gap;
  plan->cell_volume = mesh.volume();
  double diameter = 0.0;
  for (const auto& a : mesh.vertices)
    for (const auto& b : mesh.vertices) diameter = std::max(diameter, (a - b).norm());
  const auto& v = *geo.vessel;
  double radius = v.R(0.0);
  for (int k = 0; k <= 100; ++k) radius = std::min(radius, v.R((diameter + dp / kUm) * kUm * k / 100.0));
  plan->reservoir_radius = radius / kUm;
  const long wanted = r.integer("cells.inflow.reservoir_cells");
  const double area = M_PI * plan->reservoir_radius * plan->reservoir_radius;
  plan->reservoir_length = static_cast<double>(wanted) * plan->cell_volume / (plan->discharge_haematocrit * area);
  bodies::Lumen lumen;
  lumen.length = plan->reservoir_length;
  lumen.radius = plan->reservoir_radius;
  bodies::GrowthPacking o;
  o.gap = gap;
  o.periodic_x = true;
  o.membranes = &model;
  const auto grown = bodies::pack_cells_by_growth(mesh, lumen, plan->discharge_haematocrit, plan->seed, o);
  if (!grown.placement.error.empty())
    r.fail("cells.inflow.discharge_haematocrit",
           fmt::format("cannot be packed into the inlet's reservoir (radius {:.3g} um): {}", plan->reservoir_radius,
                       grown.placement.error));
  plan->reservoir_haematocrit = grown.placement.haematocrit;
  for (const auto& pl : grown.placement.cells) {
    bodies::Positions x;
    if (!pl.nodes.empty())
      x = pl.nodes;
    else
      for (const auto& q : mesh.vertices) x.push_back(pl.rotation * q + pl.centre);
    double lo = x.front().x();
    for (const auto& q : x) lo = std::min(lo, q.x());
    plan->trailing.push_back(lo);
    plan->reservoir.push_back(std::move(x));
  }
  // The entries are taken in the order they reach the inlet: by trailing node, last first.
  std::vector<std::size_t> order(plan->reservoir.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return plan->trailing[a] > plan->trailing[b]; });
  std::vector<bodies::Positions> cells;
  std::vector<double> trailing;
  for (const std::size_t k : order) cells.push_back(plan->reservoir[k]), trailing.push_back(plan->trailing[k]);
  plan->reservoir = std::move(cells);
  plan->trailing = std::move(trailing);
  const double expected = plan->discharge_haematocrit *
                          bodies::Lumen{0.0, v.length / kUm, v.radius / kUm, radius_profile_um(v)}.volume() /
                          plan->cell_volume;
  plan->pool = r.has("cells.inflow.pool") ? static_cast<std::size_t>(r.integer("cells.inflow.pool"))
                                          : static_cast<std::size_t>(std::ceil(1.5 * expected)) + 2;
  plan->park_centre = Eigen::Vector3d((v.length + 3.0 * geo.open_buffer) / kUm + 0.5 * diameter, 0.0, 0.0);
  notes.push_back(fmt::format(
      "cells: through the inlet at a discharge haematocrit of {:g}: a reservoir of {} cells ({:.4g} um long, radius "
      "{:.3g} um, haematocrit {:.4f}) conveyed at the inlet's mean speed; a pool of {} cells ({:.1f} expected in "
      "the vessel), the spares parked past the outlet; one cell every {:.3g} um of inflow on average",
      plan->discharge_haematocrit, plan->reservoir.size(), plan->reservoir_length, plan->reservoir_radius,
      plan->reservoir_haematocrit, plan->pool, expected,
      plan->reservoir_length / static_cast<double>(plan->reservoir.size())));
  return plan;
}

}  // namespace

CellsInFlow read_cells(const CaseReader& r, const Geometry<3>& geo, double dp, double inertia_scale) {
  CellsInFlow out;
  if (!r.has("cell"))
    r.fail("cells", "needs the membrane model: give the `cell` section (its keys all have defaults: `cell: {}`)");
  bodies::MembraneModel model = read_membrane_model(r);
  model.mass *= inertia_scale;
  const bodies::MembraneMesh mesh = read_cell_mesh(r);
  const double gap = r.optional_quantity("cells.gap").value_or(dp) / kUm;
  const auto& dom = geo.domain;
  out.period_x = dom.periodic[0] ? (dom.hi[0] - dom.lo[0]) / kUm : 0.0;

  // Where the lumen's wall is, seen by the cells (um): the vessel's radius profile.
  std::optional<bodies::CylinderWall> wall;
  if (geo.vessel) {
    bodies::CylinderWall w;
    w.radius = geo.vessel->radius / kUm;
    if (auto profile = radius_profile_um(*geo.vessel)) w.radius_at = profile;
    wall = w;
  }

  const bool listed = r.list_size("cells.at") > 0, by_haematocrit = r.has("cells.haematocrit");
  std::vector<bodies::CellPlacement> placements;
  if (r.has("cells.inflow")) {
    out.inflow = inflow_plan(r, geo, mesh, model, gap, dp, out.notes);
    bodies::CellPlacement parked;  // every cell of the pool parked, disc facing the flow
    parked.rotation = orientation(Eigen::Vector3d::UnitX());
    parked.centre = out.inflow->park_centre;
    placements.assign(out.inflow->pool, parked);
  } else {
    if (listed && by_haematocrit)
      r.fail("cells.haematocrit", "contradicts cells.at: place the cells by hand or at a haematocrit, not both");
    if (!listed && !by_haematocrit)
      r.fail("cells", "places no cell: give cells.at (a list of centres), cells.haematocrit or cells.inflow");
    placements = by_haematocrit ? packed_placements(r, geo, mesh, model, gap, out.notes)
                                : listed_placements(r, mesh, wall, dom, gap);
  }

  bodies::CellContact contact(r.quantity("cells.contact_range") / kUm,
                              r.quantity("cells.contact_stiffness") * 1e3);  // N/m -> nN/um
  if (wall) contact.set_wall(*wall);
  if (out.period_x > 0.0) contact.set_periodic_x(out.period_x);
  out.population = std::make_unique<bodies::CellPopulation>(mesh, model, placements, contact);
  if (out.inflow)
    for (std::size_t c = 0; c < out.population->size(); ++c) out.population->set_mode(c, bodies::CellMode::parked);
  out.time_step_safety = r.quantity("cells.time_step_safety");
  out.cytoplasm = r.choice("cell.interior") == "cytoplasm";
  out.immersed = r.choice("cells.coupling") == "immersed_boundary";
  out.cytoplasm_viscosity = r.quantity("cell.cytoplasm_viscosity");
  out.vertex_clearance = 0.75 * dp / kUm;
  if (const double b = r.quantity("cells.barrier_range"); b > 0.0) {
    if (out.immersed)
      r.fail("cells.barrier_range", "needs cells.coupling: markers (the immersed boundary has fluid on both sides)");
    if (out.cytoplasm || r.choice("cell.interior") != "empty")
      r.fail("cells.barrier_range", "needs cell.interior: empty (the barrier pushes fluid out of the cells)");
    if (b < 0.5)
      r.fail("cells.barrier_range",
             fmt::format("is {:g} spacings: the lattice is cleared within barrier_range - 0.5 "
                         "spacings of the membranes, so it must be at least 0.5 (0.8 is typical)",
                         b));
    out.barrier_range = b * dp / kUm;
    out.barrier_strength = r.quantity("cells.barrier_strength");
    out.surface_clearance = (b - 0.5) * dp / kUm;
    out.vertex_clearance = 0.5 * dp / kUm;  // no lattice point on a marker
  }
  for (std::size_t c = 0; c < out.population->size(); ++c) {
    const auto x = out.population->cell(c).positions();
    Eigen::Vector3d lo = x.front(), hi = x.front();
    for (const auto& q : x) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
    out.vertices.push_back(x);
    out.lo.push_back(lo.array() - std::max(out.surface_clearance, out.vertex_clearance));
    out.hi.push_back(hi.array() + std::max(out.surface_clearance, out.vertex_clearance));
  }
  const double edge = checked_membrane_edge(r, mesh, dp);
  out.notes.push_back(fmt::format(
      "cells: {} red blood cells of {} vertices (edges up to {:.3g} um, spacing {:.3g} um), mass {:.4g} pg{}",
      out.population->size(), mesh.vertices.size(), edge, dp / kUm, model.mass / 1e-15,
      inertia_scale != 1.0 ? fmt::format(" (x {:g}, fluid.inertia_scale)", inertia_scale) : ""));
  return out;
}

}  // namespace hemosph::app
