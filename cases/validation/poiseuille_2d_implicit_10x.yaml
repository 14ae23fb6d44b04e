# Start-up plane Poiseuille flow (Morris, Fox & Zhu 1997) as in poiseuille_2d.yaml, with the laminar
# viscosity implicit (viscosity/implicit_morris_1997.hpp) and the time step held at 10x the explicit
# viscous limit 0.125 h^2/nu (7.8125e-5 s at L/40, 3.125e-4 s at L/20). The sound speed is the
# automatic one, 10 U (the explicit case raises it to where the two limits meet). Passes when every
# row is within its tolerance and within 1.5x of the explicit run's error at the same resolution.
name: poiseuille_2d_implicit_10x
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [0.3 mm, 1 mm]
  periodic: [x]
particles:
  spacing: 25 um            # L/40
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
  viscosity: morris_1997
  implicit_viscosity: true
time:
  end: 1.5 s
  max_step: 0.00078125 s        # 10x the explicit viscous limit at L/40
output:
  interval: 0.075 s
validation:
  type: morris1997_poiseuille
  reference: reference/morris1997_startup_poiseuille_couette.csv
  tolerance: 0.01
  transient_tolerance: 0.01
  baseline: poiseuille_2d.yaml
  baseline_ratio: 1.5
  quick:
    particles.spacing: 50 um   # L/20
    time.max_step: 0.003125 s     # 10x the explicit viscous limit at L/20
