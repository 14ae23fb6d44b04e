# expect: use grain_radius
dimension: 3
domain: {min: [0 mm, 0 mm, 0 mm], max: [0.8 mm, 0.8 mm, 0.8 mm], periodic: [x, y, z]}
porous_matrix: {porosity: 0.6, grain_radius: 0.16 mm, gap: 60 um}
particles: {spacing: 20 um}
fluid: {density: 1000 kg/m^3, kinematic_viscosity: 1.0e-6 m^2/s}
time: {end: 2 ms}
