# Womersley flow in a 2D periodic channel at alpha = 0.5 (quasi-steady) as in
# womersley_channel_lowalpha_2d.yaml, with the incompressible scheme (docs/isph.md) and the laminar
# viscosity implicit: no acoustic or viscous step limit; the step is held at 1.25 ms (time.max_step,
# below) for the wall shear stress's phase. Every row within its tolerance and within 1.5x of the
# explicit error.
name: womersley_channel_lowalpha_2d_isph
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
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  # The wall shear stress's phase sets the step: its error (explicit 0.20 deg at 22 680 steps) is
  # 0.53 / 0.45 / 0.23 deg at the force limit's 5.2 ms (T/154) / 2.5 ms / 1.25 ms, so 1.25 ms (T/640,
  # 720 steps, 31x fewer than the explicit run) keeps it within 1.5x; every other row holds at 5.2 ms.
  max_step: 1.25 ms
  end: 0.9 s                # the transient (e-folding h^2/(2.47 nu) = 13 ms) is gone after 0.1 s
output:
  interval: 0.1 s
validation:
  baseline: womersley_channel_lowalpha_2d.yaml
  baseline_ratio: 1.5
  type: womersley
  reference: reference/womersley_flowrate_wss.csv
  tolerance: 0.02           # the issue's 2 % amplitude target
  phase_tolerance: 2 deg
