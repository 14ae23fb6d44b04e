# expect: once is not available here: the viscosity is implicit
dimension: 2
domain:
  min: [0, 0]
  max: [1 mm, 1 mm]
  periodic: [x]
particles:
  spacing: 50 um
fluid:
  kinematic_viscosity: 1.0e-6 m^2/s
walls:
  - side: y_min
  - side: y_max
time:
  end: 0.1 s
body_force:
  mean: [1.0e-4 m/s^2, 0]
methods:
  implicit_viscosity: true
  pairs: once
