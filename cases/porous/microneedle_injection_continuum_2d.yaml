# microneedle_injection_2d.yaml with the dermis as a continuum (issue 23): the same 1200 drug
# particles in the first 0.1 mm below the needles' tips, the same injection (23 um/s superficial),
# but carried by the Darcy-Brinkman flow of injection_continuum_flow_2d.yaml (run first, 6 s): in the
# pores at the Darcy velocity over the porosity 0.5, diffusing at D over a tortuosity factor, no
# grains to reflect off. The factor is the resolved matrix's: 1.73 makes this walk's diffusion-only
# fraction (flow_scale 0) the resolved one's, 0.047 +- 0.004 at 30 s (1.46, the Rayleigh-Perrins
# conductivity of a square array of cylinders at solid fraction 0.5, gives 0.063; the jitter narrows
# some throats). It tests the continuum model the 3D injection uses against the resolved 2D walk
# (docs/porous.md): 0.489 +- 0.018 past 2 mm at 30 s there.
name: microneedle_injection_continuum_2d
dimension: 2
domain:                       # the flow case's domain: one needle's cell of the array
  min: [-0.4 mm, 0 mm]
  max: [0.4 mm, 3.4 mm]
  periodic: [x]
drug_particles:
  count: 1200
  diffusivity: 1.38e-8 m^2/s  # Table 3-1
  flow: injection_continuum_flow_2d.yaml
  tortuosity_factor: 1.73     # fitted to the resolved matrix's diffusion-only 0.047 (see above)
  region: {min: [-0.4 mm, 3.3 mm], max: [0.4 mm, 3.4 mm]}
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
    drug_particles.trials: 2
