# expect: no longer connect in 2D
dimension: 2
domain: {min: [0 mm, 0 mm], max: [1 mm, 1 mm]}
drug_particles:
  region: {min: [0 mm, 0.5 mm], max: [1 mm, 1 mm]}
  depth_plane: 0.2 mm
  matrix: {porosity: 0.3, grain_radius: 20 um}
time: {end: 1 s}
