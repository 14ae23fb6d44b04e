# expect: drug_particles.tortuosity_factor: is needed with a flow through a continuum porous_medium
dimension: 2
domain: {min: [-0.4 mm, 0 mm], max: [0.4 mm, 3.4 mm], periodic: [x]}
drug_particles:
  flow: ../../cases/porous/injection_continuum_flow_2d.yaml
  region: {min: [-0.4 mm, 3.3 mm], max: [0.4 mm, 3.4 mm]}
  depth_plane: 2 mm
time: {end: 10 s}
