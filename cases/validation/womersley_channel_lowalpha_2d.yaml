# Womersley flow in a 2D periodic channel at low alpha = h sqrt(omega / nu) = 0.5 (Womersley 1955): quasi-steady.
# Water between walls at y = +-h, h = 0.178 mm, driven by the 0.8 s oscillating body force
# A/rho cos(omega t): the regime of microvessels, where the flow follows the forcing almost in
# phase (flow-rate amplitude 99.5 % of the steady value). Same metrics as womersley_channel_2d.
name: womersley_channel_lowalpha_2d
dimension: 2
vessel:
  shape: channel
  radius: 178.412 um        # h = 0.5 sqrt(nu / omega): alpha = 0.5
  length: 107.047 um        # 6 spacings, periodic
particles:
  spacing: 17.8412 um       # h/10
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
  sound_speed: 5 mm/s       # 10x the steady centre-line speed scale U_C = A h^2 / (2 mu) = 0.5 mm/s
body_force:
  amplitude: [3.1416e-2 m/s^2, 0]  # A/rho: U_C = 0.5 mm/s, Re = 0.18
  period: 0.8 s
  phase: 90 deg             # sin(omega t + 90 deg) = cos(omega t), the convention of the tables
methods:
  viscosity: morris_1997
time:
  end: 0.9 s                # the transient (e-folding h^2/(2.47 nu) = 13 ms) is gone after 0.1 s
output:
  interval: 0.1 s
validation:
  type: womersley
  reference: reference/womersley_flowrate_wss.csv
  tolerance: 0.02           # the issue's 2 % amplitude target
  phase_tolerance: 2 deg
