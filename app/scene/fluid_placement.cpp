// SPDX-License-Identifier: MIT
// The fluid particles: the solver is made from the model, then the fluid goes on the lattice
// lo + (k + 1/2) dp inside the fluid region (or at the geometry's own fluid points, in vessels),
// with the initial velocity (uniform plus a shear) and the hydrostatic density where asked.
#include <fmt/format.h>

#include <array>

#include "app/case/vectors.hpp"
#include "app/scene/draft.hpp"
#include "app/scene/initial_conditions.hpp"
#include "fluid/multi_index.hpp"

namespace hemosph::app::scene {
namespace {

// Every lattice point lo + (k + 1/2) dp of the fluid region, in order (x fastest).
template <int D, class F>
void for_each_lattice_point(const CaseReader& r, const Geometry<D>& geo, double dp, F&& f) {
  std::array<long, D> k0{}, k1{};
  for (int a = 0; a < D; ++a) {
    const auto A = static_cast<std::size_t>(a);
    k0[A] = static_cast<long>(std::ceil((geo.region_lo[a] - geo.lattice_origin[a]) / dp - 0.5 - 1e-9));
    k1[A] = static_cast<long>(std::floor((geo.region_hi[a] - geo.lattice_origin[a]) / dp - 0.5 + 1e-9));
    if (k1[A] < k0[A])
      r.fail("fluid.region", fmt::format("holds no lattice point along {} at spacing {:g} m", axis_name(a), dp));
  }
  std::array<long, D> k = k0;
  do {
    fluid::Vec<D> x;
    for (int a = 0; a < D; ++a)
      x[a] = geo.lattice_origin[a] + (static_cast<double>(k[static_cast<std::size_t>(a)]) + 0.5) * dp;
    f(x);
  } while (fluid::next_index(k, k0, k1));
}

}  // namespace

template <int D>
void place_fluid(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  // The wall probe of a vessel and the validation monitors read the walls' surface geometry.
  if (S.layout.vessel || r.has("validation")) d.model.wall_geometry = true;
  const fluid::Model<D>& m = d.model;
  const Geometry<D>& geo = d.geometry;
  S.solver = std::make_unique<fluid::Solver<D>>(m, geo.domain);
  fluid::ParticleSet<D>& p = S.solver->particles();
  const double g = m.gravity.norm();
  d.hydrostatic = r.boolean("fluid.hydrostatic_start") && g > 0.0;
  if (d.hydrostatic) {
    d.up = -m.gravity / g;
    d.surface = extent_along<D>(geo.region_lo, geo.region_hi, d.up).second;
  }
  const fluid::Vec<D> v_uniform = to_vec<D>(r.vector("fluid.initial_velocity"));
  const double shear = r.quantity("fluid.initial_shear_rate");
  const double y_mid = 0.5 * (geo.region_lo[1] + geo.region_hi[1]);
  const InitialConditions<D> initial(r);
  if (initial.has_pressure()) d.hydrostatic = false;  // the expression sets the pressure
  auto add = [&](const fluid::Vec<D>& x, double volume) {
    const double rho = initial.has_pressure() ? fluid::eos_density(m.eos, initial.pressure(x) + d.background)
                                              : d.start_density(x, false);
    if (!(rho > 0.0) || !std::isfinite(rho))
      r.fail("initial_conditions.pressure", fmt::format("the equation of state has no density for the pressure at x = "
                                                        "({}) m (below the background pressure's tension limit)",
                                                        fmt::join(x.data(), x.data() + D, ", ")));
    const std::size_t i = p.add(fluid::Kind::fluid, x, m.rho0 * volume, rho, d.mu());
    if (initial.has_velocity()) {
      p.velocity[i] = initial.velocity(x);
    } else {
      p.velocity[i] = v_uniform;
      p.velocity[i][0] += shear * (x[1] - y_mid);
    }
  };
  if (!geo.fluid_points.empty()) {
    for (const auto& fp : geo.fluid_points) add(fp.position, fp.volume);
  } else {
    const double volume = d.particle_volume();
    for_each_lattice_point<D>(r, geo, m.dp, [&](const fluid::Vec<D>& x) {
      if (geo.holds_fluid(x)) add(x, volume);
    });
  }
  if (p.n_real == 0) r.fail("particles.spacing", "no fluid particle fits in the fluid region at this spacing");
  S.layout.fluid_count = p.n_real;
  if constexpr (D == 3) {
    if (d.cells && d.cells->cytoplasm)
      S.notes.push_back(
          fmt::format("cells: {} cytoplasm particles ({:g} Pa*s, viscosity ratio {:.3g}) inside the membranes",
                      d.cells->tag_cytoplasm(p), d.cells->cytoplasm_viscosity, d.cells->cytoplasm_viscosity / d.mu()));
  }
}

template void place_fluid<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void place_fluid<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene
