// SPDX-License-Identifier: MIT
// The drug_particles case, read and checked (app/porous/drug_walk.hpp runs it): the container,
// the start (needle or region), the matrix, the drift (uniform, or from a force by Einstein's
// relation), the flow case, the depth plane and the step; and the per-trial matrix and starts.
#pragma once
#include <fmt/format.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "app/case/reader.hpp"
#include "app/case/vectors.hpp"
#include "app/errors.hpp"
#include "app/geometry.hpp"
#include "bodies/porous/overlapping_grains.hpp"
#include "fluid/brownian_drug.hpp"

namespace hemosph::app::drug_walk {

constexpr double kAvogadro = 6.02214076e23;  // 1/mol (SI 2019, exact)

template <int D>
struct Walk {
  fluid::DrugContainer<D> box;
  double diffusivity = 0.0, plane = 0.0, end = 0.0, probe = 0.0, interval = 0.0, dt = 0.0, step_length = 0.0;
  fluid::Vec<D> drift = fluid::Vec<D>::Zero();
  double force_drift = 0.0, molecules = 0.0;  // drift from drug_particles.force_per_particle
  std::size_t count = 0;
  int trials = 1;
  std::uint64_t seed = 1, matrix_seed = 1;
  std::optional<Needle<D>> needle;
  fluid::Vec<D> region_lo, region_hi;
  bool has_matrix = false;
  double porosity = 1.0, grain_radius = 0.0;
  std::optional<double> dose, effective;
  double volume_below = 0.0;  // m^3 (2D: times drug_particles.thickness, or per metre)
  bool per_metre = false;
  double tolerance = 0.01;         // validation.tolerance
  std::string flow_case;           // drug_particles.flow: a fluid case whose steady velocity carries the drug
  double flow_scale = 1.0;         // drug_particles.flow_scale: the frozen velocity times this
  double flow_grain_radius = 0.0;  // of the flow case's porous_matrix (0: none)
  // A flow through a continuum porous_medium (Darcy-Brinkman): the SPH velocity is the superficial
  // (Darcy) one; the drug moves in the pore liquid at that velocity over the medium's porosity and
  // diffuses at D over its tortuosity factor (the volume-averaged transport equation,
  // eps dc/dt + u_s . grad c = div(eps (D / tau) grad c), Bear 1972, ch. 10).
  double flow_porosity = 1.0;  // porous_medium.porosity of the flow case (1: no medium)
  double tortuosity = 1.0;     // drug_particles.tortuosity_factor, D / D_pore
  double pore_diffusivity() const { return diffusivity / tortuosity; }
  double velocity_factor() const { return flow_scale / flow_porosity; }  // frozen SPH velocity -> drug's
};

namespace walk_sections {

// The box the drug moves in (domain; a cylindrical container inside it).
template <int D>
void read_box(const CaseReader& r, Walk<D>& w) {
  w.box.lo = to_vec<D>(r.vector("domain.min"));
  w.box.hi = to_vec<D>(r.vector("domain.max"));
  for (int a = 0; a < D; ++a)
    if (!(w.box.hi[a] > w.box.lo[a])) r.fail("domain.max", "must exceed domain.min on every axis");
  for (int a : r.axes("domain.periodic")) w.box.periodic[static_cast<std::size_t>(a)] = true;
  if (w.box.periodic[D - 1])
    r.fail("domain.periodic",
           fmt::format("the depth axis ({}) cannot be periodic: the depth plane counts what crossed it",
                       D == 2 ? "y" : "z"));
  if (auto rc = r.optional_quantity("drug_particles.cylinder_radius")) {
    if (D != 3) r.fail("drug_particles.cylinder_radius", "a cylindrical container is 3D");
    w.box.cylinder_radius = *rc;
    w.box.cylinder_axis = 0.5 * (w.box.lo + w.box.hi);
    for (int a = 0; a < D - 1; ++a) {
      if (w.box.periodic[static_cast<std::size_t>(a)])
        r.fail("drug_particles.cylinder_radius", "the cylinder's lateral axes cannot be periodic");
      if (*rc > 0.5 * (w.box.hi[a] - w.box.lo[a]) * (1.0 + 1e-12))
        r.fail("drug_particles.cylinder_radius",
               "is larger than half the domain's width: the cylinder (about the domain's centre) must fit in it");
    }
  }
}

// The ensemble: diffusivity, count, trials, seed, and the depth plane that counts crossings.
template <int D>
void read_particles(const CaseReader& r, Walk<D>& w) {
  w.diffusivity = r.quantity("drug_particles.diffusivity");
  w.count = static_cast<std::size_t>(r.integer("drug_particles.count"));
  w.trials = static_cast<int>(r.integer("drug_particles.trials"));
  w.seed = static_cast<std::uint64_t>(r.integer("drug_particles.seed"));
  w.plane = r.quantity("drug_particles.depth_plane");
  if (w.plane <= w.box.lo[D - 1] || w.plane >= w.box.hi[D - 1])
    r.fail("drug_particles.depth_plane",
           fmt::format("must lie inside the domain's depth range ({:g} m, {:g} m)", w.box.lo[D - 1], w.box.hi[D - 1]));
}

// Where the drug starts: a microneedle or a box.
template <int D>
void read_start(const CaseReader& r, Walk<D>& w) {
  w.needle = read_needle<D>(r, "drug_particles");
  if (w.needle) {
    const auto& n = *w.needle;
    fluid::Vec<D> base = n.tip;
    base[D - 1] += n.length;
    for (int a = 0; a < D; ++a) {
      const double reach = a == D - 1 ? 0.0 : n.base_radius;
      if (n.tip[a] - reach < w.box.lo[a] || base[a] + reach > w.box.hi[a] * (1.0 + 1e-12) + 1e-300)
        r.fail("drug_particles.needle.tip", "the needle (tip, length, base) reaches outside the domain");
    }
    if (w.box.cylinder_radius && n.base_radius > *w.box.cylinder_radius)
      r.fail("drug_particles.needle.base_diameter", "the needle's base is wider than the cylinder");
  } else if (r.has("drug_particles.region")) {
    w.region_lo = to_vec<D>(r.vector("drug_particles.region.min"));
    w.region_hi = to_vec<D>(r.vector("drug_particles.region.max"));
    for (int a = 0; a < D; ++a)
      if (!(w.region_hi[a] > w.region_lo[a]) || w.region_lo[a] < w.box.lo[a] || w.region_hi[a] > w.box.hi[a])
        r.fail("drug_particles.region", "must be a box with max > min inside the domain");
  } else {
    r.fail("drug_particles",
           "give where the drug starts: drug_particles.needle (a microneedle) or drug_particles.region (a box)");
  }
}

// The porous matrix of overlapping grains (the dermis), if any.
template <int D>
void read_matrix(const CaseReader& r, Walk<D>& w) {
  if (r.has("drug_particles.matrix")) {
    w.has_matrix = true;
    w.porosity = r.quantity("drug_particles.matrix.porosity");
    w.grain_radius = r.quantity("drug_particles.matrix.grain_radius");
    w.matrix_seed = static_cast<std::uint64_t>(r.integer("drug_particles.matrix.seed"));
    // The pore space of overlapping grains percolates above porosity ~0.32 in 2D (~0.03 in 3D,
    // Torquato 2002, ch. 9): below, the drug would be trapped in closed pores.
    const double percolation = D == 2 ? 0.35 : 0.05;
    if (w.porosity < percolation)
      r.fail("drug_particles.matrix.porosity",
             fmt::format("is below {:.2f}: the pores of overlapping {} no longer connect in {}D (percolation at ~{})",
                         percolation, D == 2 ? "discs" : "spheres", D, D == 2 ? "0.32" : "0.03"));
    for (int a = 0; a < D; ++a)
      if (w.grain_radius * 4.0 > w.box.hi[a] - w.box.lo[a])
        r.fail("drug_particles.matrix.grain_radius",
               "is over a quarter of the domain's width: the matrix would not be a medium");
  }
}

// The flow case's continuum porous_medium, if any: its porosity and the tortuosity factor turn
// the SPH (superficial) velocity and the molecular diffusivity into the pore liquid's. The medium
// must fill the walk's domain (an interface between the medium and clear fluid would need the
// walk's concentration jump conditions, which it does not have).
template <int D>
void read_continuum(const CaseReader& r, const CaseReader& fr, Walk<D>& w) {
  if (!fr.has("porous_medium")) {
    if (r.has("drug_particles.tortuosity_factor"))
      r.fail("drug_particles.tortuosity_factor",
             "applies to a flow through a continuum porous_medium; the flow case " + fr.file() + " has none");
    return;
  }
  if (!fr.has("porous_medium.porosity"))
    r.fail("drug_particles.flow", "rides a porous_medium without porosity (" + fr.file() +
                                      "): give porous_medium.porosity there; the drug moves in the pores at the "
                                      "Darcy velocity over it");
  if (!r.has("drug_particles.tortuosity_factor"))
    r.fail("drug_particles.tortuosity_factor",
           "is needed with a flow through a continuum porous_medium: the factor D / D_pore by which the medium "
           "slows diffusion in its pores (a drug_walk_matrix case measures it: 1.47 for overlapping spheres at "
           "porosity 0.5, docs/porous.md)");
  if (fr.has("porous_medium.region")) {
    const auto lo = fr.vector("porous_medium.region.min"), hi = fr.vector("porous_medium.region.max");
    for (int a = 0; a < D; ++a)
      if (lo[static_cast<std::size_t>(a)] > w.box.lo[a] || hi[static_cast<std::size_t>(a)] < w.box.hi[a])
        r.fail("drug_particles.flow",
               "the flow case's porous_medium.region must cover the whole domain for drug particles to ride it "
               "(the walk has no medium-to-clear-fluid interface); remove the region or widen it");
  }
  w.flow_porosity = fr.quantity("porous_medium.porosity");
  w.tortuosity = r.quantity("drug_particles.tortuosity_factor");
}

// A flow case whose fluid carries the drug (drug_particles.flow), and that it fits this case.
template <int D>
void read_flow(const CaseReader& r, Walk<D>& w) {
  if (r.has("drug_particles.flow_scale") && !r.has("drug_particles.flow"))
    r.fail("drug_particles.flow_scale", "scales the flow of drug_particles.flow: give the flow case too");
  w.flow_scale = r.quantity("drug_particles.flow_scale");
  if (r.has("drug_particles.tortuosity_factor") && !r.has("drug_particles.flow"))
    r.fail("drug_particles.tortuosity_factor",
           "is the pore-space slowing of diffusion in the continuum porous_medium of drug_particles.flow: give that "
           "flow case (with drug_particles.matrix the grains themselves slow the walk)");
  if (auto f = r.optional_text("drug_particles.flow")) {
    w.flow_case = (std::filesystem::path(r.directory()) / *f).lexically_normal().string();
    if (!file_exists(w.flow_case)) r.fail("drug_particles.flow", "file not found: " + w.flow_case);
    if (w.has_matrix)
      r.fail("drug_particles.matrix",
             "contradicts drug_particles.flow: in a flow the drug particles reflect off the flow case's own "
             "porous_matrix (the grains its fluid went around); give the matrix there");
    // The flow case's own errors are reported against its file; here only that it fits.
    const CaseReader fr(w.flow_case);
    if (fr.dimension() != D)
      r.fail("drug_particles.flow", fmt::format("is a {}D case; this one is {}D", fr.dimension(), D));
    if (fr.has("drug_particles") || fr.has("stretch") || !fr.has("domain"))
      r.fail("drug_particles.flow", "must be a fluid case with a `domain` (the box the drug moves in)");
    std::array<bool, D> periodic{};
    for (int a : fr.axes("domain.periodic")) periodic[static_cast<std::size_t>(a)] = true;
    const fluid::Vec<D> lo = to_vec<D>(fr.vector("domain.min")), hi = to_vec<D>(fr.vector("domain.max"));
    for (int a = 0; a < D; ++a)
      if (std::abs(lo[a] - w.box.lo[a]) > 1e-9 * (hi[a] - lo[a]) ||
          std::abs(hi[a] - w.box.hi[a]) > 1e-9 * (hi[a] - lo[a]) ||
          periodic[static_cast<std::size_t>(a)] != w.box.periodic[static_cast<std::size_t>(a)])
        r.fail("domain", "must be the flow case's domain (min, max, periodic): the drug moves in its fluid");
    if (fr.has("porous_matrix")) w.flow_grain_radius = matrix_grain_radius(fr);
    read_continuum(r, fr, w);
    if (fr.list_size("obstacles") > 0)
      r.fail("drug_particles.flow",
             "a flow with listed obstacles is not supported: the drug particles see a flow case's porous_matrix "
             "(grains of one radius), not its obstacles");
  }
}

// The dose and the volume below the plane that turn a count into a concentration.
template <int D>
void read_dose(const CaseReader& r, Walk<D>& w) {
  w.dose = r.optional_quantity("drug_particles.dose");
  w.effective = r.optional_quantity("drug_particles.effective_concentration");
  if (w.effective && !w.dose)
    r.fail("drug_particles.effective_concentration",
           "needs drug_particles.dose (the count becomes a concentration only through the dose)");
  const double height = w.plane - w.box.lo[D - 1];
  w.volume_below = height;
  if (w.box.cylinder_radius)
    w.volume_below *= M_PI * *w.box.cylinder_radius * *w.box.cylinder_radius;
  else
    for (int a = 0; a < D - 1; ++a) w.volume_below *= w.box.hi[a] - w.box.lo[a];
  if (auto t = r.optional_quantity("drug_particles.thickness")) {
    if (D != 2) r.fail("drug_particles.thickness", "is the out-of-plane thickness of a 2D domain: remove it in 3D");
    w.volume_below *= *t;
  } else if (D == 2) {
    w.per_metre = true;
  }
}

// Drift: a uniform drift (drift_velocity) and the force on each cluster (Einstein).
template <int D>
void read_drift(const CaseReader& r, Walk<D>& w) {
  if (auto v = r.optional_vector("drug_particles.drift_velocity")) w.drift = to_vec<D>(*v);
  const double force = r.quantity("drug_particles.force_per_particle");
  if (force != 0.0) {
    if (!w.dose)
      r.fail("drug_particles.force_per_particle",
             "needs drug_particles.dose: the molecules per particle set the drift a force gives");
    if (!(w.diffusivity > 0.0))
      r.fail("drug_particles.force_per_particle", "needs drug_particles.diffusivity > 0 (the mobility is D / k_B T)");
    w.molecules = *w.dose * kAvogadro / static_cast<double>(w.count);
    w.force_drift =
        fluid::drift_from_force(force, w.diffusivity, w.molecules, r.quantity("drug_particles.temperature"));
    w.drift[D - 1] -= w.force_drift;  // downward
  }
  if (!(w.diffusivity > 0.0) && w.drift.norm() == 0.0)
    r.fail("drug_particles.diffusivity", "is 0 and nothing drifts the particles: they would not move");
}

// Times, the tolerance of the validation, and the step of the walk.
template <int D>
void read_times(const CaseReader& r, Walk<D>& w) {
  w.tolerance = r.quantity("validation.tolerance");
  w.end = r.quantity("time.end");
  w.interval = r.optional_quantity("output.interval").value_or(w.end / 20.0);
  w.probe = r.optional_quantity("output.probe_interval").value_or(w.interval / 10.0);
  if (w.interval > w.end * (1.0 + 1e-12)) r.fail("output.interval", "is longer than the run (time.end)");
  if (w.probe > w.interval * (1.0 + 1e-12)) r.fail("output.probe_interval", "is longer than output.interval");
  // The step: a step length (rms, per axis) small against the grains (mirroring at a curved
  // surface is accurate to O(step / radius)) or against the domain without grains.
  double smallest = 1e300;
  for (int a = 0; a < D; ++a) smallest = std::min(smallest, w.box.hi[a] - w.box.lo[a]);
  const double grain = w.has_matrix ? w.grain_radius : w.flow_grain_radius;  // the walk's grains, or the flow's
  w.step_length =
      r.optional_quantity("drug_particles.step_length").value_or(grain > 0.0 ? 0.1 * grain : 0.01 * smallest);
  if (grain > 0.0 && w.step_length > 0.5 * grain)
    r.fail("drug_particles.step_length",
           fmt::format("is over half the grain radius ({:g} m): steps would jump through grains", 0.5 * grain));
  double dt = w.probe;
  if (w.diffusivity > 0.0) dt = std::min(dt, w.step_length * w.step_length / (2.0 * w.pore_diffusivity()));
  if (w.drift.norm() > 0.0) dt = std::min(dt, w.step_length / w.drift.norm());
  w.dt = w.probe / std::ceil(w.probe / dt * (1.0 - 1e-12));
}

}  // namespace walk_sections

template <int D>
Walk<D> read_walk(const CaseReader& r) {
  using namespace walk_sections;
  Walk<D> w;
  read_box(r, w);
  read_particles(r, w);
  read_start(r, w);
  read_matrix(r, w);
  read_flow(r, w);
  read_dose(r, w);
  read_drift(r, w);
  read_times(r, w);
  return w;
}

template <int D>
bodies::OverlappingGrains<D> make_matrix(const Walk<D>& w, int trial) {
  std::function<bool(const fluid::Vec<D>&)> keep_out;
  if (w.needle) {
    const Needle<D> n = *w.needle;
    const double R = w.grain_radius;
    keep_out = [n, R](const fluid::Vec<D>& c) { return n.contains(c, R); };  // the needle displaced the tissue
  }
  return bodies::OverlappingGrains<D>(w.box.lo, w.box.hi, w.box.periodic, w.porosity, w.grain_radius,
                                      w.matrix_seed + static_cast<std::uint64_t>(trial), keep_out);
}

// Uniform random starts in the needle (or region), outside grains and the container.
template <int D, class Grains>
std::vector<fluid::Vec<D>> starts(const Walk<D>& w, const Grains& grains, int trial) {
  fluid::Vec<D> lo = w.region_lo, hi = w.region_hi;
  if (w.needle) {
    lo = w.needle->tip, hi = w.needle->tip;
    for (int a = 0; a < D - 1; ++a) lo[a] -= w.needle->base_radius, hi[a] += w.needle->base_radius;
    hi[D - 1] += w.needle->length;
  }
  std::mt19937_64 rng(0x5eed0000ULL + w.seed + static_cast<std::uint64_t>(trial));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<fluid::Vec<D>> x;
  for (std::size_t tries = 0; x.size() < w.count; ++tries) {
    if (tries > 1000 * w.count + 100000)
      throw InputError("could not place the drug particles: the start region is covered by grains");
    fluid::Vec<D> y;
    for (int a = 0; a < D; ++a) y[a] = lo[a] + u(rng) * (hi[a] - lo[a]);
    if (w.needle && !w.needle->contains(y)) continue;
    if (grains.find(y) >= 0 || !w.box.contains(y)) continue;
    x.push_back(y);
  }
  return x;
}

}  // namespace hemosph::app::drug_walk
