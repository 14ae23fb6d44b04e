# Womersley flow in a 2D periodic channel, alpha = h sqrt(omega / nu) = 3 (Womersley 1955).
# Water between walls at y = +-h, h = 1.07047 mm, driven by the 0.8 s oscillating body force
# A/rho cos(omega t) from rest. After the start-up transient (e-folding time h^2/(2.47 nu) = 0.46 s)
# the last period is compared with the exact solution: amplitude and phase of the centre-line
# velocity, the flow rate and the wall shear stress (from the force gathered on the wall particles).
name: womersley_channel_2d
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
  viscosity: morris_1997
time:
  end: 4 s                  # 5 periods
output:
  interval: 0.1 s
validation:
  type: womersley
  reference: reference/womersley_flowrate_wss.csv
  tolerance: 0.02           # the issue's 2 % amplitude target
  phase_tolerance: 2 deg
  quick:
    particles.spacing: 107.047 um  # h/10
    vessel.length: 642.282 um
    time.end: 4 s
