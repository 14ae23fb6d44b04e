# expect: open_boundaries.outlet.non_reflecting: cannot take a reversing inflow
dimension: 2
domain: {min: [0 mm, 0 mm], max: [2 mm, 1 mm]}
walls: [{side: y_min}, {side: y_max}]
particles: {spacing: 50 um}
fluid: {kinematic_viscosity: 1.0e-6 m^2/s}
open_boundaries:
  axis: x
  inlet: {profile: parabolic, mean_speed: 0.1 mm/s, amplitude: 0.2 mm/s}
  outlet: {pressure: 0 Pa, non_reflecting: true}
time: {end: 0.1 s}
