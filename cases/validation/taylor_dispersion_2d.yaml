# Drug particles carried by an SPH flow (drug_particles.flow): Taylor-Aris dispersion in steady
# plane Poiseuille flow. The channel flow of taylor_dispersion_flow_2d.yaml is run first with the
# fluid solver and frozen; particles released in a thin band across the channel spread along it at
# D_eff = D [1 + (2/105) Pe^2] (Wooding 1960, Aris 1956), Pe = U h / D = 10 with U the mean velocity
# and h the half-width: 2.9 times the molecular D. D = 8.3e-10 m^2/s is lidocaine's in water (a
# Stokes-Einstein estimate); h^2 / D = 300 s, so the run spans 6 of them and the slope is taken
# over the last two thirds.
name: taylor_dispersion_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [0.3 mm, 1 mm]
  periodic: [x]
drug_particles:
  count: 20000
  diffusivity: 8.333e-10 m^2/s
  flow: taylor_dispersion_flow_2d.yaml
  region:
    min: [0.1 mm, 0 mm]
    max: [0.11 mm, 1 mm]
  depth_plane: 0.5 mm
  step_length: 10 um          # h/50: the reflection at the walls and the flow's shear resolved
time:
  end: 1800 s
output:
  interval: 300 s
validation:
  type: taylor_dispersion
  tolerance: 0.03             # the frozen SPH profile (0.12 % in U at L/40, 0.24 % in Pe^2) and the step
  quick:
    drug_particles.count: 5000
