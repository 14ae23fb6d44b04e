# Calibrating a random porous matrix to a target Darcy permeability (the porous-media issue: "a
# YAML option to calibrate the matrix to a target permeability"). At a fixed porosity and layout,
# Stokes flow is geometrically similar, so K = k d^2 with k = K/d^2 a property of the layout:
# porous_matrix.target_permeability sets the grain diameter d = sqrt(K / k). Kozeny-Carman's k is
# the first guess; this matrix (random grains at porosity 0.7, 2D) measures k = K/d^2 itself
# (darcy_permeability's first row), and the case gives that value as permeability_factor: the
# measured K then meets the target (row |K / target - 1|). Step 1, with Kozeny-Carman's k: see
# docs/porous.md (the gap the calibration closes).
name: darcy_matrix_calibrated_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1.6 mm, 1.6 mm]
  periodic: [x, y]
porous_matrix:
  porosity: 0.7
  target_permeability: 5e-10 m^2
  permeability_factor: 0.02707   # K/d^2 measured in step 1 (Kozeny-Carman's 0.0216 gave K = 6.27e-10 m^2)
  gap: 30 um
  layout: random
  seed: 1
particles:
  spacing: 10 um
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [1.0e-4 m/s^2, 0]
methods:
  viscosity: morris_1997
time:
  end: 0.02 s
output:
  interval: 0.002 s
validation:
  type: darcy_permeability
  reference: ../validation/reference/porous_kozeny_carman_ergun.csv
  force_tolerance: 0.01
  # One cell of ~50 random grains: K of one realisation scatters about the layout's mean by 7 %
  # (seeds 1, 2, 3 at this radius: K/d^2 = 0.0276, 0.0256, 0.0241); 10 % is 1.5 of that scatter.
  tolerance: 0.10
