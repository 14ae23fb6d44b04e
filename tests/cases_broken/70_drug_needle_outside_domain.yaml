# expect: reaches outside the domain
dimension: 2
domain: {min: [-1 mm, 0 mm], max: [1 mm, 4 mm]}
drug_particles:
  needle: {tip: [0 mm, 3.6 mm], length: 600 um}
  depth_plane: 2 mm
time: {end: 1 s}
