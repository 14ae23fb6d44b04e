# expect: brings cells in through an inlet: it needs a vessel with open_boundaries
dimension: 3
vessel: {shape: tube, radius: 5 um, length: 16 um}
particles: {spacing: 0.8 um}
fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s}
body_force: {mean: [384 m/s^2, 0, 0]}
cell: {vertices: 252}
cells:
  inflow: {discharge_haematocrit: 0.2}
time: {end: 1 ms}
