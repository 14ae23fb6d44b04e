# expect: needs drug_particles.dose
dimension: 2
domain: {min: [-1 mm, 0 mm], max: [1 mm, 4 mm]}
drug_particles:
  needle: {tip: [0 mm, 3.4 mm]}
  depth_plane: 2 mm
  force_per_particle: 0.0005 N
time: {end: 1 s}
