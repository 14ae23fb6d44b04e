# Womersley flow through an open pipe, alpha = R sqrt(omega / nu) = 3 (Womersley 1955): water in a
# tube of radius R = 1.07047 mm (the periodic pipe row's), at rest at t = 0, fed through an inlet
# buffer with Womersley's developed profile of the oscillating mean speed 0.2 mm/s sin(omega t)
# (T = 0.8 s, reversing every half period) and drained through an outlet buffer at 0 Pa
# (docs/open_boundaries.md). The last period's pressure gradient against Womersley's amplitude and
# phase for that flow rate, and the velocity profile halfway along against the inlet's.
name: womersley_open_pipe_3d
dimension: 3
vessel:
  shape: tube
  radius: 1.07047 mm        # R
  length: 3.21141 mm        # 3 R (the sound speed, 40 L / T, grows with the length)
particles:
  spacing: 89.2058 um       # R/12
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
open_boundaries:
  axis: x
  inlet:
    profile: womersley
    amplitude: 0.2 mm/s     # Re = 0.2 mm/s 2R / nu = 0.43
    period: 0.8 s
  outlet:
    pressure: 0 Pa
methods:
  viscosity: morris_1997
time:
  end: 1.6 s                # 2 periods (start-up e-folding R^2/(5.78 nu) = 0.2 s)
output:
  interval: 0.1 s
validation:
  type: womersley_open
  tolerance: 0.02           # the periodic row's 2 % amplitude target
  phase_tolerance: 2 deg
  quick:
    particles.spacing: 107.047 um  # R/10, as the periodic pipe row's quick variant
