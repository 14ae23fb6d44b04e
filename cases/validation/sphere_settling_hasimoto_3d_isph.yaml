# The free sphere of sphere_settling_hasimoto_3d.yaml (a Bullet rigid body in a periodic cubic array,
# solid fraction 0.05, pulled back by the whole drive so the box's momentum stays zero; drag against
# Hasimoto 1959 with Sangani & Acrivos 1982) under the incompressible scheme (docs/isph.md). Free
# bodies keep the explicit central viscosity (monaghan_2005; the implicit solve takes the Morris form,
# which free bodies refuse), so the step is the viscous limit at the explicit case's cfl_viscous, the
# same as the weakly compressible run's acoustic step (1.6e-4 s at the quick spacing): what it checks
# is the rigid body's force and ledger under the projection, not a speed-up.
name: sphere_settling_hasimoto_3d_isph
dimension: 3
domain:
  min: [0 mm, 0 mm, 0 mm]
  max: [1 mm, 1 mm, 1 mm]
  periodic: [x, y, z]
obstacles:
  - center: [0.5 mm, 0.5 mm, 0.5 mm]
    radius: 0.228539 mm       # (3 * 0.05 / (4 pi))^(1/3) L
    name: sphere
    motion: free
    density: 1000 kg/m^3
    acceleration: [-0.02 m/s^2, 0, 0]  # -g L^3 / V_sphere: the drive on the whole cell, reversed
particles:
  spacing: 41.6667 um         # L/24: a = 5.5 spacings
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [1.0e-3 m/s^2, 0, 0]
methods:
  integrator: isph
  viscosity: monaghan_2005    # central form (free bodies: angular momentum conserved)
  shifting: lind_2012
time:
  cfl_viscous: 0.4            # as the explicit case (measured stable there to 0.4-0.8 in 3D)
  end: 1.2 s                  # 14 relaxation times of the mean flow, rho V_fluid / (6 pi mu a K) = 0.088 s
output:
  interval: 0.05 s
validation:
  baseline: sphere_settling_hasimoto_3d.yaml
  baseline_ratio: 1.5
  type: sphere_array
  tolerance: 0.05             # the coupling issue's 5 % on the periodic Stokes drag
  force_tolerance: 0.01
  quick:
    particles.spacing: 62.5 um  # L/16
    time.end: 0.5 s           # 5.7 relaxation times
