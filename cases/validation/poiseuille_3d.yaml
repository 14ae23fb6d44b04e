# Start-up plane Poiseuille flow in 3D (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214).
# Fluid at rest between fixed walls 1 mm apart (y = 0 and y = L), driven from t = 0 by a body force
# along x, periodic along x and z: the 2D case's flow computed by the 3D solver. Checks the laminar
# viscosity (Eq. 3-11) with no-slip walls against the series solution at the published times and at
# steady state.
name: poiseuille_3d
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
  viscosity: morris_1997
time:
  end: 1.5 s                # 1.5 viscous times L^2/nu: the slowest mode has decayed to 4e-7
output:
  interval: 0.075 s
validation:
  type: morris1997_poiseuille
  reference: reference/morris1997_startup_poiseuille_couette.csv
  tolerance: 0.01            # steady state: the issue target
  transient_tolerance: 0.01  # start-up rows
  quick:
    time.end: 0.225 s          # the start-up rows up to 0.225 s; no steady-state row
