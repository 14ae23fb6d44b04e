# expect: cannot take a reversing inflow
dimension: 3
vessel: {shape: tube, radius: 5 um, length: 16 um}
particles: {spacing: 0.8 um}
fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s}
open_boundaries:
  axis: x
  inlet: {profile: parabolic, mean_speed: 1 mm/s, amplitude: 1.5 mm/s, period: 0.8 s}
cell: {vertices: 252}
cells:
  inflow: {discharge_haematocrit: 0.2}
time: {end: 1 ms}
