# expect: red blood cells are 3D bodies
dimension: 2
vessel: {shape: channel, radius: 5 um, length: 16 um}
particles: {spacing: 0.5 um}
fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s}
body_force: {mean: [384 m/s^2, 0]}
time: {end: 1 ms}
cell: {}
cells: {at: [{center: [8 um, 0]}]}
