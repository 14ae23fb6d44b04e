# Plane Poiseuille flow through an open channel: fluid at rest between fixed walls 1 mm apart
# (y = 0 and y = H), fed from t = 0 through an inlet buffer at x = 0 with the developed parabolic
# profile of mean speed U and drained through an outlet buffer at x = L held at zero gauge
# pressure (Tafuni et al. 2018 buffers; docs/open_boundaries.md). No body force: the pressure drop
# drives the flow. Checks, at steady state, the velocity profile halfway along against the
# parabola, the pressure gradient against -12 mu U / H^2, the outlet pressure, and the mass balance.
name: poiseuille_open_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [2 mm, 1 mm]
particles:
  spacing: 25 um            # H/40
  smoothing_ratio: 1.0
  kernel: quintic           # h = dp, as the periodic Poiseuille row
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
walls:
  - side: y_min
  - side: y_max
open_boundaries:
  axis: x
  inlet:
    profile: parabolic
    mean_speed: 1 mm/s        # Re = U H / nu = 1
  outlet:
    pressure: 0 Pa
methods:
  viscosity: morris_1997
time:
  end: 2 s                  # 2 viscous times H^2/nu; one fluid transit L/U
output:
  interval: 0.1 s
validation:
  type: open_channel_poiseuille
  tolerance: 0.01            # RMS profile error over the peak speed: the periodic row's steady tolerance
  pressure_tolerance: 0.05   # pressure gradient (relative) and outlet pressure (over the drop)
  quick:
    particles.spacing: 50 um   # H/20
