// SPDX-License-Identifier: MIT
#include "app/validation/monitor.hpp"

#include <array>

#include "app/errors.hpp"
#include "app/validation/validation_types.hpp"

namespace hemosph::app {
namespace {

// The flow experiment's validation types and the monitor each one makes: the one table of them
// (validation_types.hpp lists the names from it, the schema allows exactly these).
template <int D>
struct FlowValidation {
  std::string_view name, what;
  std::unique_ptr<Monitor<D>> (*make)(const Scene<D>&);
};

template <int D>
constexpr std::array<FlowValidation<D>, 18> kFlowValidations{{
    {"morris1997_poiseuille", "start-up plane Poiseuille flow against its series solution (Morris et al. 1997)",
     [](const Scene<D>& s) { return make_startup_channel_monitor(s, false); }},
    {"morris1997_couette", "start-up plane Couette flow against its series solution (Morris et al. 1997)",
     [](const Scene<D>& s) { return make_startup_channel_monitor(s, true); }},
    {"hydrostatic", "wall pressure and wall force of a fluid at rest under gravity",
     [](const Scene<D>& s) { return make_hydrostatic_monitor(s); }},
    {"womersley", "pulsatile channel or pipe flow against Womersley's solution",
     [](const Scene<D>& s) { return make_womersley_monitor(s); }},
    {"womersley_open",
     "oscillating flow through an open channel or tube: pressure gradient and profile against Womersley's solution",
     [](const Scene<D>& s) { return make_open_womersley_monitor(s); }},
    {"stenosis_lubrication", "flow rate and pressure drop of a stenosis against its Stokes flow (extended lubrication)",
     [](const Scene<D>& s) { return make_stenosis_monitor(s); }},
    {"stenosis_open",
     "pressure drop of a stenosed vessel with open ends at the inlet's flow rate against its Stokes flow (extended "
     "lubrication)",
     [](const Scene<D>& s) { return make_open_stenosis_monitor(s); }},
    {"cylinder_array", "Stokes drag of a square array of cylinders against Sangani & Acrivos (1982)",
     [](const Scene<D>& s) { return make_cylinder_array_monitor(s, false); }},
    {"darcy_permeability", "Darcy permeability of a periodic cell of the porous matrix, reported against Kozeny-Carman",
     [](const Scene<D>& s) { return make_cylinder_array_monitor(s, true); }},
    {"diffusion_erfc", "a solute slab diffusing against the erfc solution",
     [](const Scene<D>& s) { return make_diffusion_erfc_monitor(s); }},
    {"sphere_array", "drag of a dilute periodic array of spheres (Hasimoto 1959)",
     [](const Scene<D>& s) { return make_sphere_array_monitor(s); }},
    {"open_channel_poiseuille",
     "Poiseuille flow through an open channel or pipe (inlet and outlet buffers): profile, pressure gradient, outlet "
     "pressure, mass balance",
     [](const Scene<D>& s) { return make_open_channel_monitor(s); }},
    {"darcy_injection",
     "a flow rate injected through a resolved porous matrix between open ends: the pressure it needs against Darcy "
     "at the measured permeability, the outlet pressure, mass balance",
     [](const Scene<D>& s) { return make_darcy_injection_monitor(s); }},
    {"brinkman_channel", "channel through a porous medium against the Brinkman profile",
     [](const Scene<D>& s) { return make_brinkman_channel_monitor(s); }},
    {"jeffery_rotation", "a free body rotating in shear against Jeffery's orbit",
     [](const Scene<D>& s) { return make_jeffery_monitor(s); }},
    {"rbc_capillary", "a red cell in a capillary: its speed over the bulk mean, shape, area and volume",
     [](const Scene<D>& s) { return make_rbc_capillary_monitor(s); }},
    {"fahraeus_lindqvist",
     "red cells in a straight tube: relative apparent viscosity against Pries et al. (1992), plasma reference run",
     [](const Scene<D>& s) { return make_fahraeus_lindqvist_monitor(s); }},
    {"rbc_shear", "a red cell in shear: tumbling or tank-treading",
     [](const Scene<D>& s) {
       return make_rbc_shear_monitor(s, s.validation->regime, s.cells ? s.cells->modulus_scale : 1.0);
     }},
}};

}  // namespace

std::vector<ValidationType> flow_validation_types() {
  std::vector<ValidationType> types;
  for (const auto& v : kFlowValidations<2>) types.push_back({v.name, "flow", v.what});
  return types;
}

template <int D>
std::unique_ptr<Monitor<D>> make_monitor(const Scene<D>& scene) {
  if (!scene.validation) return nullptr;
  const std::string& type = scene.validation->type;
  for (const auto& v : kFlowValidations<D>)
    if (v.name == type) return v.make(scene);
  throw InputError(type + " is not a validation of a flow case (it validates a stretching experiment or a drug walk)");
}

template std::unique_ptr<Monitor<2>> make_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app
