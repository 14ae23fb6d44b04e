# expect: give where the drug starts
dimension: 2
domain: {min: [-1 mm, 0 mm], max: [1 mm, 4 mm]}
drug_particles:
  depth_plane: 2 mm
time: {end: 1 s}
