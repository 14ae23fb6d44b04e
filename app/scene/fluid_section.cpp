// SPDX-License-Identifier: MIT
// `fluid` (density, viscosity, inertia scaling) and the choice of the viscosity model it goes with:
// free bodies and cells default to the central form of Monaghan (2005), which conserves angular
// momentum (docs/coupling.md).
#include <fmt/format.h>

#include "app/scene/draft.hpp"

namespace hemosph::app::scene {
namespace {

// methods.viscosity, with the defaults that free bodies and cells imply; returns its name.
template <int D>
std::string choose_viscosity_model(const CaseReader& r, fluid::Model<D>& m, Scene<D>& S) {
  std::string viscosity = r.optional_text("methods.viscosity").value_or("morris_1997");
  m.viscosity = *fluid::choice_by_name(fluid::kViscosityModels, viscosity);
  // Free bodies: torques need a viscosity that conserves angular momentum (docs/coupling.md).
  for (std::size_t k = 0; k < r.list_size("obstacles"); ++k) {
    const std::string motion = fmt::format("obstacles[{}].motion", k);
    if (r.choice(motion) != "free" || m.viscosity == fluid::ViscosityModel::monaghan_2005 ||
        m.viscosity == fluid::ViscosityModel::artificial)
      continue;
    if (r.has("methods.viscosity"))
      r.fail("methods.viscosity", "is " + viscosity + " but the case has a free body (obstacles[" + std::to_string(k) +
                                      "]): use monaghan_2005, the central form that conserves angular momentum (the "
                                      "Morris form passes a free disc in shear a torque that spins it 56 % too fast, "
                                      "docs/coupling.md)");
    S.notes.push_back("methods.viscosity = monaghan_2005 (central laminar form): the case has free bodies");
    m.viscosity = fluid::ViscosityModel::monaghan_2005;
    viscosity = "monaghan_2005";
  }
  // Cells rotate and tank-tread: the same default, but the Morris form stays allowed (a cell's net
  // torque matters less than a rigid body's; the capillary shape is set by pressure and shear).
  if (r.has("cells") && !r.has("methods.viscosity") && m.viscosity == fluid::ViscosityModel::morris_1997) {
    S.notes.push_back(
        "methods.viscosity = monaghan_2005 (central laminar form, angular momentum conserved): the case has cells");
    m.viscosity = fluid::ViscosityModel::monaghan_2005;
    viscosity = "monaghan_2005";
  } else if (r.has("cells") && m.viscosity == fluid::ViscosityModel::morris_1997) {
    S.notes.push_back(
        "methods.viscosity = morris_1997 with cells: its pair force does not conserve angular momentum, which "
        "errs in the torques on rotating bodies (docs/coupling.md); monaghan_2005 does not");
  }
  return viscosity;
}

}  // namespace

template <int D>
void read_fluid(const CaseReader& r, Draft<D>& d, Scene<D>& S) {
  fluid::Model<D>& m = d.model;
  // Inertia scaling (fluid.inertia_scale = s): density x s, driving accelerations / s.
  const double s_inertia = r.quantity("fluid.inertia_scale");
  S.inertia_scale = s_inertia;
  m.rho0 = r.quantity("fluid.density") * s_inertia;
  const std::string viscosity = choose_viscosity_model(r, m, S);
  const auto nu_in = r.optional_quantity("fluid.kinematic_viscosity");
  const auto mu_in = r.optional_quantity("fluid.dynamic_viscosity");
  if (nu_in && mu_in)
    r.fail("fluid.dynamic_viscosity", "give either kinematic_viscosity or dynamic_viscosity, not both");
  d.nu = nu_in ? *nu_in / s_inertia : mu_in ? *mu_in / m.rho0 : 0.0;
  if (m.viscosity != fluid::ViscosityModel::artificial) {
    if (!nu_in && !mu_in)
      r.fail("fluid",
             "methods.viscosity = " + viscosity + " needs fluid.kinematic_viscosity or fluid.dynamic_viscosity");
    if (d.nu == 0.0)
      r.fail(nu_in ? "fluid.kinematic_viscosity" : "fluid.dynamic_viscosity",
             "is zero but methods.viscosity = " + viscosity +
                 " is a physical viscosity; use artificial for inviscid flow");
  } else if (nu_in || mu_in) {
    S.notes.push_back("methods.viscosity = artificial: the fluid viscosity given is not used by the momentum equation");
  }
  m.artificial_alpha = r.quantity("methods.artificial_alpha");
}

template void read_fluid<2>(const CaseReader&, Draft<2>&, Scene<2>&);
template void read_fluid<3>(const CaseReader&, Draft<3>&, Scene<3>&);

}  // namespace hemosph::app::scene
