# Start-up plane Couette flow (Morris, Fox & Zhu 1997, J. Comput. Phys. 136:214).
# Fluid at rest between walls 1 mm apart (y = 0 and y = L) in a periodic channel; from t = 0 the
# upper wall slides along x at V0 = 2.5e-5 m/s. Checks the laminar viscosity (Eq. 3-11) with no-slip walls against
# the series solution at the published times and at steady state.
name: couette_2d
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
  viscosity: morris_1997
time:
  end: 1.5 s                # 1.5 viscous times L^2/nu: the slowest mode has decayed to 4e-7
output:
  interval: 0.075 s
validation:
  type: morris1997_couette
  reference: reference/morris1997_startup_poiseuille_couette.csv
  tolerance: 0.01            # steady state: the issue target
  transient_tolerance: 0.01  # start-up rows
  quick:
    particles.spacing: 50 um   # L/20
