# expect: contradicts open_boundaries.inlet.waveform
dimension: 2
domain:
  min: [0, 0]
  max: [2 mm, 1 mm]
particles:
  spacing: 50 um
fluid:
  kinematic_viscosity: 1.0e-6 m^2/s
walls:
  - side: y_min
  - side: y_max
open_boundaries:
  inlet:
    mean_speed: 1 mm/s
    waveform: waveform_nan.csv
time:
  end: 0.1 s
