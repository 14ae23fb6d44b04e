# The flow of cases/validation/taylor_dispersion_2d.yaml: steady plane Poiseuille flow of water in a
# channel 1 mm wide (walls at y = 0 and 1 mm), periodic along x, driven by a body force: mean
# velocity F L^2 / (12 nu) = 16.7 um/s. 1.5 viscous times L^2/nu: the slowest start-up mode has
# decayed to 4e-7 (as cases/validation/poiseuille_2d.yaml).
name: taylor_dispersion_flow_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [0.3 mm, 1 mm]
  periodic: [x]
particles:
  spacing: 25 um            # L/40: the steady profile within 0.12 % (docs/validation.md); at L/20 D_eff is 2 % low
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [2.0e-4 m/s^2, 0]
walls:
  - side: y_min
  - side: y_max
methods:
  viscosity: morris_1997
time:
  end: 1.5 s
output:
  interval: 0.5 s
  snapshots: false
