# Start-up plane Poiseuille flow (Morris, Fox & Zhu 1997) as in poiseuille_2d.yaml, with the
# incompressible scheme: a pressure Poisson equation per step instead of a sound speed
# (fluid/pressure/ppe_cummins_rudman_1999.hpp, docs/isph.md) and the laminar viscosity implicit
# (Crank-Nicolson). No acoustic limit: the step is held at 7.5 ms, 24x the explicit viscous limit
# 0.125 h^2/nu at L/20 (the force limit would allow 0.125 s, but the first published time, 22.5 ms,
# needs three steps to resolve a boundary layer that young). Passes when every row is within its
# tolerance and within 1.5x of the explicit run's error at the same resolution.
name: poiseuille_2d_isph
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [0.3 mm, 1 mm]
  periodic: [x]
particles:
  spacing: 50 um            # L/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [2.0e-4 m/s^2, 0]
walls:
  - side: y_min
  - side: y_max
methods:
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  end: 1.5 s
  max_step: 7.5 ms
output:
  interval: 0.075 s
validation:
  type: morris1997_poiseuille
  reference: reference/morris1997_startup_poiseuille_couette.csv
  tolerance: 0.01
  transient_tolerance: 0.015              # 1.5 x the explicit case's 1 %: the rows below hold the ratio itself
  baseline: poiseuille_2d.yaml
  baseline_ratio: 1.5
