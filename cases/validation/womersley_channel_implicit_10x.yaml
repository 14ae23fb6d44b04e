# Womersley flow at alpha = 3 as in womersley_channel_2d.yaml, with the laminar viscosity implicit
# (viscosity/implicit_morris_1997.hpp) and the time step held at 10x the explicit viscous limit.
# Passes when every row is within its tolerance and within 1.5x of the explicit run's error at the
# same resolution. (100x is not a meaningful test at this alpha: the step would be T/22 at h/20 and
# T/5.6 at h/10, and the acoustic limit of any sound speed that keeps Mach <= 0.1 is 12-23x.)
name: womersley_channel_implicit_10x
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
  sound_speed: 2.5 mm/s     # 10x the oscillating speed scale F/omega = 0.11 mm/s (Eq. 3-19), 5x U_C: the
                            # acoustic limit then allows 10x the viscous one at h/10
body_force:
  amplitude: [8.7266e-4 m/s^2, 0]  # A/rho: U_C = 0.5 mm/s, Re = U_C 2h/nu = 1.1
  period: 0.8 s
  phase: 90 deg             # sin(omega t + 90 deg) = cos(omega t), the convention of the tables
methods:
  viscosity: morris_1997
  implicit_viscosity: true
time:
  end: 4 s                  # 5 periods
  max_step: 3.581 ms        # 10x the explicit viscous limit 0.125 h^2/nu at h/20 (T/223)
output:
  interval: 0.1 s
validation:
  type: womersley
  reference: reference/womersley_flowrate_wss.csv
  tolerance: 0.02           # the issue's 2 % amplitude target
  phase_tolerance: 2 deg
  baseline: womersley_channel_2d.yaml
  baseline_ratio: 1.5
  quick:
    particles.spacing: 107.047 um  # h/10
    vessel.length: 642.282 um
    time.end: 4 s
    time.max_step: 14.325 ms  # 10x the explicit viscous limit at h/10 (T/56)
