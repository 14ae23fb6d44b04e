# expect: expected 'time, value' numbers (s, m/s)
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
    waveform: waveform_bad_row.csv
time:
  end: 0.1 s
