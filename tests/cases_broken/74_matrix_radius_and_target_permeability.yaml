# expect: give either grain_radius or target_permeability
dimension: 2
domain: {min: [0 mm, 0 mm], max: [1.6 mm, 1.6 mm], periodic: [x, y]}
porous_matrix:
  porosity: 0.7
  grain_radius: 80 um
  target_permeability: 5e-10 m^2
  layout: random
particles: {spacing: 10 um}
fluid: {kinematic_viscosity: 1.0e-6 m^2/s}
body_force: {mean: [1.0e-4 m/s^2, 0]}
time: {end: 0.02 s}
