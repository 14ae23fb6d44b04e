# Womersley flow at alpha = 0.5 (the quasi-steady regime of microvessels) as in
# womersley_channel_lowalpha_2d.yaml, with the laminar viscosity implicit and the time step held at
# 100x the explicit viscous limit. Passes when every row is within its tolerance and within 1.5x of
# the explicit run's error at the same resolution.
name: womersley_channel_lowalpha_implicit_100x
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
  sound_speed: 0.5 mm/s     # 10x U_C = 0.05 mm/s: the acoustic limit is then 330x the viscous one
body_force:
  amplitude: [3.1416e-3 m/s^2, 0]  # A/rho: U_C = 0.05 mm/s, a tenth of the explicit case's (the flow is
                                   # linear in A; the rows are relative)
  period: 0.8 s
  phase: 90 deg             # sin(omega t + 90 deg) = cos(omega t), the convention of the tables
methods:
  viscosity: morris_1997
  implicit_viscosity: true
time:
  max_step: 3.979 ms        # 100x the explicit viscous limit 0.125 h^2/nu (T/201)
  end: 0.9 s                # the transient (e-folding h^2/(2.47 nu) = 13 ms) is gone after 0.1 s
output:
  interval: 0.1 s
validation:
  type: womersley
  reference: reference/womersley_flowrate_wss.csv
  tolerance: 0.02           # the issue's 2 % amplitude target
  phase_tolerance: 2 deg
  baseline: womersley_channel_lowalpha_2d.yaml
  baseline_ratio: 1.5
