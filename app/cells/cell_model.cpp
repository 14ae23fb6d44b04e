// SPDX-License-Identifier: MIT
#include "app/cells/cell_model.hpp"

#include "bodies/cells/evans_fung_1972.hpp"

namespace hemosph::app {

bodies::MembraneModel read_membrane_model(const CaseReader& r) {
  bodies::MembraneModel m;
  m.shear_modulus = r.quantity("cell.shear_modulus");
  m.max_extension = r.quantity("cell.max_extension");
  m.power_exponent = r.quantity("cell.power_exponent");
  m.bending_modulus = r.quantity("cell.bending_modulus");
  m.area_modulus_global = r.quantity("cell.area_modulus_global");
  m.area_modulus_local = r.quantity("cell.area_modulus_local");
  m.volume_modulus = r.quantity("cell.volume_modulus");
  m.membrane_viscosity = r.quantity("cell.membrane_viscosity");
  m.mass = r.quantity("cell.mass");
  return m;
}

bodies::MembraneMesh read_cell_mesh(const CaseReader& r) {
  return bodies::make_evans_fung_mesh(bodies::geodesic_frequency_for(static_cast<int>(r.integer("cell.vertices"))));
}

}  // namespace hemosph::app
