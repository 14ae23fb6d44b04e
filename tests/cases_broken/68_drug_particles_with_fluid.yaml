# expect: move without a fluid: remove `fluid`
dimension: 2
domain: {min: [0 mm, 0 mm], max: [1 mm, 1 mm]}
drug_particles:
  region: {min: [0 mm, 0.5 mm], max: [1 mm, 1 mm]}
  depth_plane: 0.2 mm
fluid:
  density: 1000 kg/m^3
time: {end: 1 s}
