# expect: compress the inflow or the body force, not both
dimension: 2
domain:
  min: [0 um, 0 um]
  max: [80 um, 40 um]
particles:
  spacing: 4 um
fluid:
  kinematic_viscosity: 1.0e-6 m^2/s
walls:
  - side: y_min
  - side: y_max
open_boundaries:
  axis: x
  inlet:
    profile: parabolic
    mean_speed: 1 mm/s
    amplitude: 0.5 mm/s
    time_compression: 10
  outlet:
    pressure: 0 Pa
body_force:
  mean: [1.0e-4 m/s^2, 0]
  amplitude: [0.5e-4 m/s^2, 0]
  time_compression: 10
time:
  end: 0.1 s
