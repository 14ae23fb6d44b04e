# expect: applies to a flow through a continuum porous_medium
dimension: 2
domain: {min: [-0.4 mm, 0 mm], max: [0.4 mm, 3.4 mm], periodic: [x]}
drug_particles:
  flow: ../../cases/porous/injection_flow_2d.yaml
  tortuosity_factor: 1.5
  region: {min: [-0.4 mm, 3.3 mm], max: [0.4 mm, 3.4 mm]}
  depth_plane: 2 mm
time: {end: 10 s}
