# The 3D microneedle study with the drug injected (issue 23): one needle of a square array 0.8 mm
# apart injects the drug solution at its tip (z = 3.4 mm, the skin surface at 4 mm) at 23 um/s
# superficial (0.88 uL/min per needle), and the SPH fluid of injection_continuum_flow_3d.yaml (run
# first, about 0.5 min) carries it through the dermis as a Darcy-Brinkman continuum: the drug moves
# in the pores at the Darcy velocity over the porosity 0.5 and diffuses at D over the tortuosity
# factor 1.47 that microneedle_3d's dermis (overlapping spheres at porosity 0.5) measured
# (drug_walk_matrix_3d.yaml, docs/porous.md). 4000 drug particles start in the first 0.1 mm below the
# tips and are counted below the plane 2 mm under the surface over 30 s, 3 trials. The 2D twin
# (microneedle_injection_continuum_2d.yaml) tests the continuum against the resolved 2D matrix.
# `--set drug_particles.flow_scale=F` gives the rate F x 23 um/s (creeping flow is linear in it).
name: microneedle_injection_3d
dimension: 3
domain:                       # the flow case's domain: one needle's cell of the array
  min: [-0.4 mm, -0.4 mm, 0 mm]
  max: [0.4 mm, 0.4 mm, 3.4 mm]
  periodic: [x, y]
drug_particles:
  count: 4000
  diffusivity: 1.38e-8 m^2/s  # Table 3-1
  flow: injection_continuum_flow_3d.yaml
  tortuosity_factor: 1.47     # overlapping spheres at porosity 0.5 (drug_walk_matrix_3d)
  region: {min: [-0.4 mm, -0.4 mm, 3.3 mm], max: [0.4 mm, 0.4 mm, 3.4 mm]}
  depth_plane: 2 mm           # 2 mm under the surface: the dermis-fat interface
  trials: 3
time:
  end: 30 s
output:
  interval: 5 s
  probe_interval: 0.5 s
validation:
  type: microneedle           # + the walk against the 1D volume-averaged equation (uniform flow)
  reference: microneedle_study.csv
  quick:
    drug_particles.count: 2000
    drug_particles.trials: 2
