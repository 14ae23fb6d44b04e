# expect: needs an oscillating inflow
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [2 mm, 1 mm]
particles:
  spacing: 100 um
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
    time_compression: 10
  outlet:
    pressure: 0 Pa
time:
  end: 0.1 s
