# Stokes flow through a periodic square array of cylinders (Sangani & Acrivos 1982), solid
# fraction phi = pi a^2 / L^2 = 0.4: one cylinder of boundary particles per periodic L x L cell,
# water driven by a body force along x. At steady state the dimensionless drag F/(mu U), with
# F = rho g L^2 and U the superficial velocity, is compared with the published 217.89 (Table 1);
# its inverse is the Darcy permeability K/L^2. Re = U 2a / nu = 0.0003 (Stokes).
name: cylinder_array_phi040_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1 mm, 1 mm]
  periodic: [x, y]
obstacles:
  - center: [0.5 mm, 0.5 mm]
    radius: 0.356825 mm       # sqrt(0.4 / pi) L
    name: cylinder
particles:
  spacing: 25 um              # L/40: 11 spacings across the gap
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [1.0e-4 m/s^2, 0]     # U = rho g L^2 / (mu 217.89) = 0.46 um/s
methods:
  viscosity: morris_1997
time:
  end: 0.5 s                  # 20 times the slowest viscous time of the cell, L^2 / (4 pi^2 nu) = 0.025 s
output:
  interval: 0.05 s
validation:
  type: cylinder_array
  reference: reference/cylinders_square_array_sangani_acrivos1982.csv
  tolerance: 0.05             # the issue's 5 % on the drag
  force_tolerance: 0.01       # steady force balance, obstacle vs fluid
  quick:
    particles.spacing: 33.333333 um  # L/30
    time.end: 0.3 s
