# expect: lifts the Reynolds number
dimension: 3
vessel: {shape: tube, radius: 5 um, length: 16 um}
particles: {spacing: 0.5 um, smoothing_ratio: 1.3, kernel: wendland_c2}
fluid: {density: 1025 kg/m^3, dynamic_viscosity: 1.2 mPa*s, inertia_scale: 100}
body_force: {mean: [384 m/s^2, 0, 0]}
time: {end: 1 ms}
