# Molecular diffusion of a drug (lidocaine, D = 1.38e-8 m^2/s, dissertation Table 3-1) carried by
# fluid particles at rest: a slab of 42.67 mol/m^3 (the needle's concentration) in clean water,
# periodic along x, against the exact solution (the 1D erfc of each edge summed over the periodic
# images). After 0.72 s the diffusion length sqrt(D t) is 0.1 mm = 4 particle spacings.
name: solute_diffusion_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1 mm, 0.2 mm]
  periodic: [x, y]
particles:
  spacing: 25 um
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 999 kg/m^3
  dynamic_viscosity: 1 mPa*s
  sound_speed: 1 cm/s         # at rest: only the step limit matters (acoustic 1 ms, viscous 78 us at 25 um)
solute:
  diffusivity: 1.38e-8 m^2/s
  initial: 42.67 mol/m^3
  region:
    min: [0.25 mm, 0 mm]
    max: [0.75 mm, 0.2 mm]
methods:
  viscosity: morris_1997
time:
  end: 0.7246 s               # sqrt(D t) = 0.1 mm
output:
  interval: 0.1 s
validation:
  type: diffusion_erfc
  tolerance: 0.01             # 1 % of the concentration step, everywhere
  quick:
    particles.spacing: 50 um
