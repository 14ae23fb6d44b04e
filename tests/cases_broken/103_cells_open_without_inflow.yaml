# expect: with open_boundaries cells come through the inlet: give cells.inflow
dimension: 3
vessel: {shape: tube, radius: 5 um, length: 16 um}
particles: {spacing: 0.8 um}
fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s}
open_boundaries:
  axis: x
  inlet: {profile: parabolic, mean_speed: 1 mm/s}
cell: {vertices: 252}
cells:
  at: [{center: [8 um, 0, 0], axis: [1, 0, 0]}]
time: {end: 1 ms}
