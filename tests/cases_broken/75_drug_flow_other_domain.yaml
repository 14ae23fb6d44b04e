# expect: must be the flow case's domain
dimension: 2
domain: {min: [0 mm, 0 mm], max: [0.3 mm, 2 mm], periodic: [x]}
drug_particles:
  flow: ../../cases/validation/taylor_dispersion_flow_2d.yaml
  region: {min: [0.1 mm, 0 mm], max: [0.11 mm, 1 mm]}
  depth_plane: 0.5 mm
time: {end: 10 s}
