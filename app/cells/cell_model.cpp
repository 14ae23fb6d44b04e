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
  // Capillary-number similarity: every elastic modulus times k (docs/coupling.md).
  const double k = r.quantity("cell.modulus_scale");
  m.shear_modulus *= k;
  m.bending_modulus *= k;
  m.area_modulus_global *= k;
  m.area_modulus_local *= k;
  m.volume_modulus *= k;
  return m;
}

bodies::MembraneMesh read_cell_mesh(const CaseReader& r) {
  return bodies::make_evans_fung_mesh(bodies::geodesic_frequency_for(static_cast<int>(r.integer("cell.vertices"))));
}

}  // namespace hemosph::app
