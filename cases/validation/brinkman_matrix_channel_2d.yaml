# The Brinkman check with the matrix resolved: a plane channel 4 mm wide, periodic along x, filled
# with a column of 10 square cells (pitch L = 0.4 mm) of a square array of cylinders at solid
# fraction 0.1, water driven by a body force. The matrix's permeability was measured in one
# periodic cell at the same spacing (cylinder_array_phi010_2d with L = 0.4 mm, L/40: F/(mu U) =
# 24.75, 0.3 % from Sangani & Acrivos; K = 0.0404 L^2 = 6.464e-9 m^2; at L/20: 0.04005 L^2). Brinkman's
# equation at that K (effective viscosity = mu; Da = K/h^2 = 1.6e-3, layer sqrt(K) = 80 um = 0.2 L):
# the core cells carry the Darcy flux, the flow rate is Brinkman's mean; its wall layer is thinner
# than a pore, so the wall cells are the pore-scale flow, reported with the effective viscosity that
# would fit (docs/porous.md).
name: brinkman_matrix_channel_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [0.4 mm, 4 mm]
  periodic: [x]
walls:
  - side: y_min
  - side: y_max
obstacles:
  - center: [0.2 mm, 0.2 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_0
  - center: [0.2 mm, 0.6 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_1
  - center: [0.2 mm, 1.0 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_2
  - center: [0.2 mm, 1.4 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_3
  - center: [0.2 mm, 1.8 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_4
  - center: [0.2 mm, 2.2 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_5
  - center: [0.2 mm, 2.6 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_6
  - center: [0.2 mm, 3.0 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_7
  - center: [0.2 mm, 3.4 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_8
  - center: [0.2 mm, 3.8 mm]
    radius: 0.0713648 mm   # sqrt(0.1 / pi) L
    name: row_9
particles:
  spacing: 10 um              # L/40
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [1.0e-4 m/s^2, 0]     # Darcy speed g K / nu = 0.65 um/s; Re = 1e-4
methods:
  viscosity: morris_1997
time:
  end: 0.1 s                  # 15 Darcy times K / nu and 25 pore viscous times L^2 / (4 pi^2 nu)
output:
  interval: 0.02 s
validation:
  type: brinkman_channel
  permeability: 6.464e-9 m^2  # measured at L/40 (above)
  darcy_tolerance: 0.01       # K itself is measured within 0.3 % of Sangani & Acrivos at L/40
  tolerance: 0.05             # the continuum's flow rate: O(pore / channel) = 10 % at worst; the issue's 5 %
  quick:
    particles.spacing: 20 um  # L/20
    validation.permeability: 6.408e-9 m^2   # measured at L/20 (above)
