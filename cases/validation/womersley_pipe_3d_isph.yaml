# Womersley flow in a 3D periodic pipe, alpha = 3 (Womersley 1955) as in womersley_pipe_3d.yaml,
# with the incompressible scheme (docs/isph.md) and the laminar viscosity implicit: the step is set
# by the advection and force limits, not by sound or the viscous limit. Every row within its
# tolerance and within 1.5x of the explicit error.
name: womersley_pipe_3d_isph
dimension: 3
vessel:
  shape: tube
  radius: 1.07047 mm        # R, from womersley_test_parameters.csv (alpha = 3, water, T = 0.8 s)
  length: 535.235 um        # 6 spacings, periodic
particles:
  spacing: 89.2058 um       # R/12
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
  sound_speed: 5 mm/s       # 20x the steady centre-line speed scale U_P = A R^2 / (4 mu) = 0.25 mm/s
body_force:
  amplitude: [8.7266e-4 m/s^2, 0, 0]  # A/rho, Re = U_P 2R/nu = 0.54
  period: 0.8 s
  phase: 90 deg             # sin(omega t + 90 deg) = cos(omega t), the convention of the tables
methods:
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
time:
  end: 2.4 s                # 3 periods
output:
  interval: 0.1 s
validation:
  baseline: womersley_pipe_3d.yaml
  baseline_ratio: 1.5
  type: womersley
  reference: reference/womersley_flowrate_wss.csv
  tolerance: 0.02           # the issue's 2 % amplitude target
  phase_tolerance: 2 deg
  # Flow-rate amplitude error measured at R/6, R/8, R/10: 3.4 %, 2.1 %, 1.25 %; 2 % needs R/10.
  quick:
    particles.spacing: 107.047 um  # R/10
    vessel.length: 642.282 um
