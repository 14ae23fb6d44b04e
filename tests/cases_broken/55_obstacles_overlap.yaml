# expect: overlaps (or nearly touches) an earlier obstacle
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1 mm, 1 mm]
  periodic: [x, y]
obstacles:
  - center: [0.3 mm, 0.5 mm]
    radius: 0.2 mm
  - center: [0.6 mm, 0.5 mm]
    radius: 0.2 mm
particles:
  spacing: 25 um
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
time:
  end: 0.1 s
