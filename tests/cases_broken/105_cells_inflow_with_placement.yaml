# expect: fills the vessel from its inlet: leave out cells.at and cells.haematocrit
dimension: 3
vessel: {shape: tube, radius: 5 um, length: 16 um}
particles: {spacing: 0.8 um}
fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s}
open_boundaries:
  axis: x
  inlet: {profile: parabolic, mean_speed: 1 mm/s}
cell: {vertices: 252}
cells:
  haematocrit: 0.1
  inflow: {discharge_haematocrit: 0.2}
time: {end: 1 ms}
