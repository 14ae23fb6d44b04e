# expect: the cells could not follow it
dimension: 3
vessel: {shape: tube, radius: 5 um, length: 16 um}
particles: {spacing: 0.5 um, smoothing_ratio: 1.3, kernel: wendland_c2}
fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s}
body_force: {mean: [384 m/s^2, 0, 0], amplitude: [100 m/s^2, 0, 0], period: 0.8 s, time_compression: 200}
time: {end: 1 ms}
cell: {}
cells: {at: [{center: [8 um, 0, 0], axis: [1, 0, 0]}]}
