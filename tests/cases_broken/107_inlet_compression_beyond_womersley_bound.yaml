# expect: open_boundaries.inlet.max_compressed_womersley
# A 1 mm channel pulsing at 0.8 s (Womersley R sqrt(omega / nu) = 1.4) is not quasi-steady: no compression.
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
    profile: womersley
    amplitude: 0.2 mm/s
    period: 0.8 s
    time_compression: 10
  outlet:
    pressure: 0 Pa
time:
  end: 0.1 s
