# The 75 % stenosis of stenosis_lubrication_75_2d.yaml (steady Stokes flow in the study's 40 um
# channel, against the 4th-order lubrication estimate) with the incompressible scheme: a pressure
# Poisson equation per step instead of a sound speed, the laminar viscosity implicit, Lind shifting
# to keep the particles ordered through the throat (docs/isph.md). No acoustic or viscous limit:
# the step is the probes' 10 us (the force limit allows 84 us), against 0.107 us for the explicit run,
# which is the baseline: every row within its tolerance and within 1.5x of the explicit error.
name: stenosis_lubrication_75_2d_isph
dimension: 2
vessel:
  shape: channel
  radius: 20 um             # D0 = 40 um, the study's vessel
  length: 160 um            # 4 D0: the stenosis (2 D0) and 2 D0 of straight channel, periodic
  stenosis:
    area_reduction: 75 %
particles:
  spacing: 1 um             # R0/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1025 kg/m^3      # plasma
  dynamic_viscosity: 1.2 mPa*s
body_force:
  mean: [8.8 m/s^2, 0]      # mean speed 1 mm/s in the straight channel without stenosis
methods:
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  end: 2 ms                 # about 14 e-folding times R0^2/(2.47 nu) of the start-up
output:
  interval: 0.1 ms
validation:
  type: stenosis_lubrication
  baseline: stenosis_lubrication_75_2d.yaml
  baseline_ratio: 1.5
  tolerance: 0.05           # the estimate's own truncation (its last term) is 0.04 % / 0.8 % (25 / 75 %)
  quick:                     # R0/16 for 1 ms (7 e-foldings; 0.2 % from the 2 ms flow rate); R0/10 is
    particles.spacing: 1.25 um  # 9 % off at 75 % (docs/validation.md: the convergence)
    time.end: 1 ms
