# Flow through a periodic lattice of cylinders at Re ~ 1: the case of Morris, Fox & Zhu (1997,
# J. Comput. Phys. 136:214) with the parameters of PySPH's lattice_cylinders example (L = 0.1 m,
# a = 0.02 m, phi = 0.1257, nu = 1e-6 m^2/s, body force 1.5e-7 m/s^2;
# reference/cylinders_lattice_morris1997_case.csv). The superficial velocity predicted by Sangani &
# Acrivos (1982) in Stokes flow is 5.0e-5 m/s (F/(mu U) = 29.95 interpolated in phi); at
# Re = a U / nu ~ 1 inertia raises the drag a little (measured here: 4.1 % above the Stokes value at
# L/40, where the Stokes cases at phi = 0.1-0.2 are within 1 %), inside the 5 % tolerance.
name: cylinder_lattice_morris1997_2d
dimension: 2
domain:
  min: [0 m, 0 m]
  max: [0.1 m, 0.1 m]
  periodic: [x, y]
obstacles:
  - center: [0.05 m, 0.05 m]
    radius: 0.02 m
    name: cylinder
particles:
  spacing: 2.5 mm             # L/40: 16 spacings across the cylinder, 24 across the gap
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [1.5e-7 m/s^2, 0]
methods:
  viscosity: morris_1997
time:
  end: 5000 s                 # 20 times the slowest viscous time of the cell, L^2 / (4 pi^2 nu) = 253 s
output:
  interval: 500 s
validation:
  type: cylinder_array
  reference: reference/cylinders_square_array_sangani_acrivos1982.csv
  tolerance: 0.05
  force_tolerance: 0.01
  quick:
    time.end: 3000 s          # 12 viscous times (at L/20 the drag is 3.6 % off and the cell not yet steady)
