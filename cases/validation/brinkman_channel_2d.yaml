# Fully developed flow in a plane channel filled with a Darcy-Brinkman porous medium (the continuum
# model of the skin the dissertation solved with spectral elements, 3.2.2), Da = K/h^2 = 0.01:
# a Darcy plug of speed g K / nu with Brinkman wall layers of width sqrt(K) = h/10, against the
# exact profile (Brinkman 1947; reference/brinkman_channel_profiles.csv). Water between walls
# 1 mm apart, periodic along x, driven by a body force.
name: brinkman_channel_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [0.1 mm, 1 mm]
  periodic: [x]
walls:
  - side: y_min
  - side: y_max
porous_medium:
  permeability: 2.5e-9 m^2    # Da = 0.01 at h = 0.5 mm; sqrt(K) = 50 um
particles:
  spacing: 10 um              # 5 spacings across the Brinkman layer
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [4.0e-3 m/s^2, 0]     # Darcy speed g K / nu = 1e-5 m/s
methods:
  viscosity: morris_1997
time:
  end: 0.03 s                 # 12 Darcy relaxation times K/nu = 2.5 ms
output:
  interval: 0.01 s
validation:
  type: brinkman_channel
  tolerance: 0.02
  quick:
    particles.spacing: 12.5 um  # 4 spacings across the layer (at 20 um, 2.5 spacings: 1.8 %)
