# expect: is the 3D key; in this 2D case give open_boundaries.inlet.flow_rate_per_depth
dimension: 2
domain: {min: [0 mm, 0 mm], max: [2 mm, 1 mm]}
walls: [{side: y_min}, {side: y_max}]
particles: {spacing: 50 um}
fluid: {kinematic_viscosity: 1.0e-6 m^2/s}
open_boundaries:
  axis: x
  inlet: {flow_rate: 1e-9 m^3/s}
time: {end: 0.1 s}
