# Start-up plane Poiseuille flow in 3D (periodic in x and z) as in poiseuille_3d.yaml, with the
# incompressible scheme (docs/isph.md) and the laminar viscosity implicit; the step is held at
# 7.5 ms, 24x the explicit viscous limit at L/20 (as poiseuille_2d_isph). Every row within its
# tolerance and within 1.5x of the explicit error.
name: poiseuille_3d_isph
dimension: 3
domain:
  min: [0 mm, 0 mm, 0 mm]
  max: [0.3 mm, 1 mm, 0.3 mm]
  periodic: [x, z]
particles:
  spacing: 50 um            # L/20 (L/40 would take about 16 min on 2 cores)
  smoothing_ratio: 1.0
  kernel: quintic           # with h = dp as Morris et al. (see docs/validation.md on the kernel choice)
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
  # sound speed: automatic, 10 x the steady peak speed F L^2 / (8 nu) = 2.5e-5 m/s (Eq. 3-19)
body_force:
  mean: [2.0e-4 m/s^2, 0, 0]
walls:
  - side: y_min
  - side: y_max
methods:
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  max_step: 7.5 ms
  end: 1.5 s                # 1.5 viscous times L^2/nu: the slowest mode has decayed to 4e-7
output:
  interval: 0.075 s
validation:
  baseline: poiseuille_3d.yaml
  baseline_ratio: 1.5
  type: morris1997_poiseuille
  reference: reference/morris1997_startup_poiseuille_couette.csv
  tolerance: 0.01            # steady state: the issue target
  transient_tolerance: 0.015  # 1.5 x the explicit case's 1 %: the rows below hold the ratio itself
  quick:
    time.end: 0.225 s          # the start-up rows up to 0.225 s; no steady-state row
