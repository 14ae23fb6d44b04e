# Jeffery's free disc (jeffery_disc_couette_2d.yaml: a neutrally buoyant Bullet rigid disc centred
# in plane Couette flow spins at w = -gamma/2) under the incompressible scheme (docs/isph.md): the
# pressure solve instead of the sound speed, the walls' pressure extrapolated by the solve, and the
# disc coupled through its markers with the pressure's reaction in the symmetric form (the ledger's
# fluid side, fluid/pair_terms/boundary_ledger.hpp). The viscosity stays the explicit central form
# (monaghan_2005: the torque needs angular momentum conserved; the implicit solve takes the Morris
# form only), so the step is the viscous limit, as the weakly compressible run's, whose sound speed
# is raised to match it: the same 1.8e-5 s at the quick spacing, each step with a pressure solve.
# What it checks is that a free body under the projection takes the right torque, not a speed-up.
name: jeffery_disc_couette_2d_isph
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1 mm, 1 mm]
  periodic: [x]
walls:
  - side: y_min
    velocity: [-50 um/s, 0]
  - side: y_max
    velocity: [50 um/s, 0]
obstacles:
  - center: [0.5 mm, 0.5 mm]
    radius: 62.5 um
    name: disc
    motion: free
    density: 1000 kg/m^3       # neutrally buoyant
particles:
  spacing: 12.5 um             # H/80: a = 5 spacings
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
  initial_shear_rate: 0.1 s^-1  # the steady Couette profile
methods:
  integrator: isph
  viscosity: monaghan_2005      # central form (free bodies: angular momentum conserved)
  shifting: lind_2012
time:
  end: 0.15 s                  # averaged over the last 40 %, as the explicit case
  cfl_viscous: 0.6             # the explicit case's
output:
  interval: 0.025 s
validation:
  baseline: jeffery_disc_couette_2d.yaml
  baseline_ratio: 1.5
  type: jeffery_rotation
  tolerance: 0.05              # the coupling issue's 5 %
  quick:
    particles.spacing: 15.625 um  # H/64: a = 4 spacings
    time.end: 0.1 s
