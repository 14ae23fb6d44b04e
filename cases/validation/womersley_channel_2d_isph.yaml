# Womersley flow in a 2D periodic channel, alpha = 3, as in womersley_channel_2d.yaml, with the
# incompressible scheme (docs/isph.md) and the laminar viscosity implicit: no acoustic or viscous
# step limit (the force limit sets the step, about T/100; the driving force is taken at each
# step's midpoint). Every row within its tolerance and within 1.5x of the explicit error.
name: womersley_channel_2d_isph
dimension: 2
vessel:
  shape: channel
  radius: 1.07047 mm        # h, from womersley_test_parameters.csv (alpha = 3, water, T = 0.8 s)
  length: 321.141 um        # 6 spacings, periodic
particles:
  spacing: 53.5235 um       # h/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
  sound_speed: 5 mm/s       # 10x the steady centre-line speed scale U_C = A h^2 / (2 mu) = 0.5 mm/s
body_force:
  amplitude: [8.7266e-4 m/s^2, 0]  # A/rho: U_C = 0.5 mm/s, Re = U_C 2h/nu = 1.1
  period: 0.8 s
  phase: 90 deg             # sin(omega t + 90 deg) = cos(omega t), the convention of the tables
methods:
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  end: 4 s                  # 5 periods
output:
  interval: 0.1 s
validation:
  baseline: womersley_channel_2d.yaml
  baseline_ratio: 1.5
  type: womersley
  reference: reference/womersley_flowrate_wss.csv
  tolerance: 0.02           # the issue's 2 % amplitude target
  phase_tolerance: 2 deg
  quick:
    particles.spacing: 107.047 um  # h/10
    vessel.length: 642.282 um
    time.end: 4 s
