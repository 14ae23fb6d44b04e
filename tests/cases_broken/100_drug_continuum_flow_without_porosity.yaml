# expect: rides a porous_medium without porosity
dimension: 2
domain: {min: [0 mm, 0 mm], max: [0.1 mm, 1 mm], periodic: [x]}
drug_particles:
  flow: ../../cases/validation/brinkman_channel_2d.yaml
  tortuosity_factor: 1.5
  region: {min: [0 mm, 0.4 mm], max: [0.1 mm, 0.6 mm]}
  depth_plane: 0.2 mm
time: {end: 10 s}
