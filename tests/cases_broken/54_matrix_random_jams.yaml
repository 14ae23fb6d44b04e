# expect: random placement stopped at
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1 mm, 1 mm]
  periodic: [x, y]
porous_matrix:
  porosity: 0.4
  grain_radius: 50 um
  layout: random
particles:
  spacing: 10 um
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
time:
  end: 0.1 s
