# expect: validation.quick.time.end: expected a time in s
# A quick-variant override that is not a time (NaN): refused by check, not only by validate
# (issue 24 item 12; before, check exited 0).
dimension: 2
domain:
  min: [0 m, 0 m]
  max: [0.2 m, 0.5 m]
particles:
  spacing: 10 mm
fluid:
  density: 1000 kg/m^3
  region:
    min: [0 m, 0 m]
    max: [0.2 m, 0.4 m]
gravity: [0, -9.81 m/s^2]
walls:
  - side: y_min
  - side: x_min
  - side: x_max
methods:
  viscosity: artificial
  artificial_alpha: 0.1
time:
  end: 0.5 s
validation:
  type: hydrostatic
  quick:
    time.end: .nan s
