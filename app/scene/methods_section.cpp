// SPDX-License-Identifier: MIT
// `methods` (density, diffusion, integrator, implicit viscosity, wall model, shifting, wall forces),
// `porous_medium`, the solute's diffusivity, and `time` (the step factors and cap).
#include <fmt/format.h>

#include "app/case/vectors.hpp"
#include "app/scene/draft.hpp"
#include "fluid/vector_pair_loop.hpp"

namespace hemosph::app::scene {

// methods.pair_loop, refused where it names an instruction set this CPU lacks.
template <int D>
void read_pair_loop(const CaseReader& r, fluid::Model<D>& m) {
  const std::string loop = r.choice("methods.pair_loop");
  m.pair_loop = loop == "scalar"   ? fluid::PairLoop::scalar
                : loop == "avx2"   ? fluid::PairLoop::avx2
                : loop == "avx512" ? fluid::PairLoop::avx512
                                   : fluid::PairLoop::automatic;
  try {
    (void)fluid::chosen_vector_isa(m.pair_loop);
  } catch (const std::invalid_argument& e) {
    r.fail("methods.pair_loop", e.what());
  }
}

// methods.pairs: once is refused where the model's terms need each particle's full list.
template <int D>
void read_pairs(const CaseReader& r, fluid::Model<D>& m) {
  const std::string pairs = r.choice("methods.pairs");
  m.pairs = pairs == "both"   ? fluid::PairEvaluation::both
            : pairs == "once" ? fluid::PairEvaluation::once
                              : fluid::PairEvaluation::automatic;
}

template <int D>
void read_methods(const CaseReader& r, Draft<D>& d) {
  fluid::Model<D>& m = d.model;
  m.density = *fluid::choice_by_name(fluid::kDensityModels, r.choice("methods.density"));
  m.diffusion = *fluid::choice_by_name(fluid::kDensityDiffusions, r.choice("methods.density_diffusion"));
  m.delta = r.quantity("methods.delta");
  m.xsph_epsilon = r.quantity("methods.xsph");
  m.integrator = *fluid::choice_by_name(fluid::kIntegrators, r.choice("methods.integrator"));
  m.verlet_reset_steps = static_cast<int>(r.integer("methods.verlet_reset_steps"));
  m.neighbour_skin = r.quantity("methods.neighbour_skin");
  read_pair_loop(r, m);
  read_pairs(r, m);
  if (m.integrator == fluid::IntegratorKind::isph) {
    // Incompressible SPH holds the density at rho0: the density keys have nothing to act on.
    for (const char* key : {"methods.density", "methods.density_diffusion", "methods.delta"})
      if (r.has(key))
        r.fail(key,
               "does not apply with methods.integrator: isph (the density is held at rho0 by the pressure "
               "projection; remove the key)");
    m.density = fluid::DensityModel::continuity;
    m.diffusion = fluid::DensityDiffusion::none;
  }
  m.noslip_beta_max = r.quantity("methods.noslip_beta_max");
  m.viscosity_eta2 = r.quantity("methods.viscosity_eta2");
  m.clamp_boundary_density = r.boolean("methods.boundary_density_floor");
  m.implicit_viscosity = r.boolean("methods.implicit_viscosity");
  m.implicit_tolerance = r.quantity("methods.implicit_tolerance");
  m.implicit_max_iterations = static_cast<int>(r.integer("methods.implicit_max_iterations"));
  m.pressure_tolerance = r.quantity("methods.pressure_tolerance");
  m.pressure_max_iterations = static_cast<int>(r.integer("methods.pressure_max_iterations"));
  m.pressure_density_relaxation = r.quantity("methods.pressure_density_relaxation");
  m.wall_model = *fluid::choice_by_name(fluid::kWallModels, r.choice("methods.wall_model"));
  m.shifting = r.choice("methods.shifting") == "lind_2012";
  m.shifting_A = r.quantity("methods.shifting_coefficient");
  m.shifting_free_surface = r.boolean("methods.shifting_free_surface");
  m.concentration = d.geometry.vessel.has_value();  // the vessel probes report voids
  if (r.has("porous_medium")) {
    m.inverse_permeability = 1.0 / r.quantity("porous_medium.permeability");
    if (r.has("porous_medium.region")) {
      m.porous_lo = to_vec<D>(r.vector("porous_medium.region.min"));
      m.porous_hi = to_vec<D>(r.vector("porous_medium.region.max"));
    }
  }
  m.solute = r.has("solute");
  m.solute_diffusivity = m.solute ? r.quantity("solute.diffusivity") : 0.0;
  m.lj_strength = r.optional_quantity("methods.lj_strength").value_or(m.c0 * m.c0 / 40.0);
  m.repulsive_coefficient = r.quantity("methods.repulsive_coefficient");
  m.lj_p1 = r.quantity("methods.lj_p1");
  m.lj_p2 = r.quantity("methods.lj_p2");
  m.lj_range = r.optional_quantity("methods.lj_range").value_or(m.dp);
  m.cfl_acoustic = r.quantity("time.cfl_acoustic");
  m.cfl_force = r.quantity("time.cfl_force");
  m.cfl_advection = r.quantity("time.cfl_advection");
  m.cfl_viscous = r.quantity("time.cfl_viscous");
  if (auto cap = r.optional_quantity("time.max_step")) m.max_step = *cap;
  // Free bodies and cells take their force from the explicit pair terms (the coupling ledger).
  for (std::size_t k = 0; k < r.list_size("obstacles"); ++k)
    if (r.choice(fmt::format("obstacles[{}].motion", k)) == "free") m.track_boundary_force = true;
  // Immersed-boundary cells have no markers: the ledger takes their spread instead.
  if (D == 3 && r.has("cells") && r.choice("cells.coupling") == "markers") m.track_boundary_force = true;
}

template void read_methods<2>(const CaseReader&, Draft<2>&);
template void read_methods<3>(const CaseReader&, Draft<3>&);

}  // namespace hemosph::app::scene
