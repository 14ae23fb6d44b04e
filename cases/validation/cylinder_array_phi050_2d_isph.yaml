# Stokes flow through a square array of cylinders at solid fraction 0.5 (Sangani & Acrivos 1982) as
# in cylinder_array_phi050_2d.yaml, with the incompressible scheme (docs/isph.md) and the laminar
# viscosity implicit: the step is set by the advection and force limits, not by sound or the viscous
# limit. Every row within its tolerance and within 1.5x of the explicit error.
name: cylinder_array_phi050_2d_isph
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1 mm, 1 mm]
  periodic: [x, y]
obstacles:
  - center: [0.5 mm, 0.5 mm]
    radius: 0.398942 mm       # sqrt(0.5 / pi) L
    name: cylinder
particles:
  spacing: 16.666667 um           # L/60: 12 spacings across the gap
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [1.0e-4 m/s^2, 0]     # U = rho g L^2 / (mu 532.55) = 0.19 um/s
methods:
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  end: 0.5 s                  # 20 times the slowest viscous time of the cell, L^2 / (4 pi^2 nu) = 0.025 s
output:
  interval: 0.05 s
validation:
  baseline: cylinder_array_phi050_2d.yaml
  baseline_ratio: 1.5
  type: cylinder_array
  reference: reference/cylinders_square_array_sangani_acrivos1982.csv
  tolerance: 0.05             # the issue's 5 % on the drag
  force_tolerance: 0.01       # steady force balance, obstacle vs fluid
  quick:
    particles.spacing: 25 um  # L/40
    time.end: 0.3 s
