# Stokes drag on a fixed sphere in a periodic cubic array, solid fraction 0.05 (Hasimoto 1959) as in
# sphere_array_hasimoto_3d.yaml, with the incompressible scheme (docs/isph.md) and the laminar
# viscosity implicit: the step is set by the advection and force limits, not by sound or the viscous
# limit. Every row within its tolerance and within 1.5x of the explicit error.
name: sphere_array_hasimoto_3d_isph
dimension: 3
domain:
  min: [0 mm, 0 mm, 0 mm]
  max: [1 mm, 1 mm, 1 mm]
  periodic: [x, y, z]
obstacles:
  - center: [0.5 mm, 0.5 mm, 0.5 mm]
    radius: 0.228539 mm       # (3 * 0.05 / (4 pi))^(1/3) L
    name: sphere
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
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  end: 1.2 s                  # 14 relaxation times of the mean flow, rho V_fluid / (6 pi mu a K) = 0.088 s
output:
  interval: 0.05 s
validation:
  baseline: sphere_array_hasimoto_3d.yaml
  baseline_ratio: 1.5
  type: sphere_array
  tolerance: 0.05             # the coupling issue's 5 % on the periodic Stokes drag
  force_tolerance: 0.01
  quick:
    # L/20 to the full 1.2 s, not the explicit quick's L/16 to 0.8 s: the projection approaches the
    # steady drag more slowly. Drag error at 0.8 s, L/16 and L/20: isph 1.16 %, 0.65 % (force balance
    # 0.16 % at L/20, 1.6x the explicit's), explicit 0.61 %, 0.60 %; at 1.2 s, L/20: isph 0.30 %
    # (force balance 0.07 %); L/24 (full): isph 0.13 %, explicit 0.50 %.
    particles.spacing: 50 um
    time.end: 1.2 s
