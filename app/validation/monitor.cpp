// SPDX-License-Identifier: MIT
#include "app/validation/monitor.hpp"

#include <stdexcept>

namespace hemosph::app {

template <int D>
std::unique_ptr<Monitor<D>> make_monitor(const Scene<D>& scene) {
  if (!scene.validation) return nullptr;
  const std::string& type = scene.validation->type;
  if (type == "morris1997_poiseuille") return make_startup_channel_monitor(scene, false);
  if (type == "morris1997_couette") return make_startup_channel_monitor(scene, true);
  if (type == "hydrostatic") return make_hydrostatic_monitor(scene);
  if (type == "womersley") return make_womersley_monitor(scene);
  if (type == "stenosis_lubrication") return make_stenosis_monitor(scene);
  if (type == "cylinder_array") return make_cylinder_array_monitor(scene, false);
  if (type == "darcy_permeability") return make_cylinder_array_monitor(scene, true);
  if (type == "diffusion_erfc") return make_diffusion_erfc_monitor(scene);
  if (type == "sphere_array") return make_sphere_array_monitor(scene);
  if (type == "brinkman_channel") return make_brinkman_channel_monitor(scene);
  if (type == "jeffery_rotation") return make_jeffery_monitor(scene);
  if (type == "rbc_capillary") return make_rbc_capillary_monitor(scene);
  if (type == "rbc_shear") return make_rbc_shear_monitor(scene, scene.validation->regime, scene.cell_modulus_scale);
  throw std::runtime_error("unknown validation type " + type);
}

template std::unique_ptr<Monitor<2>> make_monitor<2>(const Scene<2>&);
template std::unique_ptr<Monitor<3>> make_monitor<3>(const Scene<3>&);

}  // namespace hemosph::app
