# Start-up plane Couette flow (Morris, Fox & Zhu 1997) as in couette_2d.yaml, with the
# incompressible scheme (docs/isph.md) and the laminar viscosity implicit. The step is held at
# 2.5 ms, 32x the explicit viscous limit at L/40 and 8x at L/20 (quick; measured there: 7.5 ms leaves the first published time,
# 22.5 ms, at 10 % error: the impulsively started wall's boundary layer is then 3 steps old).
# Every row within its tolerance and within 1.5x of the explicit error.
name: couette_2d_isph
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [0.3 mm, 1 mm]
  periodic: [x]
particles:
  spacing: 25 um            # L/40
  smoothing_ratio: 1.0
  kernel: quintic           # with h = dp as Morris et al. (see docs/validation.md on the kernel choice)
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
  # sound speed: automatic, 10 x the wall speed (Eq. 3-19)
walls:
  - side: y_min
  - side: y_max
    velocity: [2.5e-5 m/s, 0]
methods:
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  max_step: 2.5 ms
  end: 1.5 s                # 1.5 viscous times L^2/nu: the slowest mode has decayed to 4e-7
output:
  interval: 0.075 s
validation:
  baseline: couette_2d.yaml
  baseline_ratio: 1.5
  type: morris1997_couette
  reference: reference/morris1997_startup_poiseuille_couette.csv
  tolerance: 0.01            # steady state: the issue target
  transient_tolerance: 0.01  # start-up rows
  quick:
    particles.spacing: 50 um   # L/20
