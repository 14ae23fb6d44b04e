# expect: steps would jump through grains
dimension: 3
domain: {min: [-1 mm, -1 mm, 0 mm], max: [1 mm, 1 mm, 4 mm]}
drug_particles:
  needle: {tip: [0 mm, 0 mm, 3.4 mm]}
  depth_plane: 2 mm
  matrix: {grain_radius: 50 um}
  step_length: 40 um
time: {end: 1 s}
