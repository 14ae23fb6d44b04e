# Darcy permeability of a 2D porous matrix at porosity 0.5 (the dissertation's skin, Table 3-1):
# 64 grains (discs of boundary particles, radius 80 um) on a jittered 8 x 8 lattice in a periodic
# 1.6 mm cell, water driven by a body force. K = mu U / (rho g) from the steady superficial
# velocity; compared with Kozeny-Carman at the same porosity (a sphere-pack law: the ratio is
# reported), with the pores open and the force balance held.
name: darcy_matrix_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1.6 mm, 1.6 mm]
  periodic: [x, y]
porous_matrix:
  porosity: 0.5
  grain_radius: 80 um         # 8 spacings; the lattice gap is then 0.507 a = 4 spacings
  gap: 30 um                  # 3 spacings at least between jittered grains
  layout: jittered_lattice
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
  end: 0.02 s                 # 20 viscous times of a pore, pitch^2 / (4 pi^2 nu) = 1 ms
output:
  interval: 0.002 s
validation:
  type: darcy_permeability
  reference: ../validation/reference/porous_kozeny_carman_ergun.csv
  force_tolerance: 0.01
  quick:
    domain.max: [0.8 mm, 0.8 mm]   # 4 x 4 grains
    time.end: 0.01 s
