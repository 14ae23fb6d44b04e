# Womersley flow through an open 2D channel, alpha = h sqrt(omega / nu) = 3 (Womersley 1955): water
# between walls at y = +-h (h = 1.07047 mm, the periodic row's), at rest at t = 0, fed through an
# inlet buffer with Womersley's developed profile of the oscillating mean speed 0.2 mm/s
# sin(omega t) (T = 0.8 s; the flow reverses every half period, through both buffers) and drained
# through an outlet buffer at 0 Pa (docs/open_boundaries.md). No body force: the pressure gradient
# drives the flow. After the start-up (e-folding h^2/(2.47 nu) = 0.46 s) the last period's pressure
# gradient against Womersley's amplitude and phase for that flow rate, and the velocity profile
# halfway along against the inlet's.
name: womersley_open_channel_2d
dimension: 2
vessel:
  shape: channel
  radius: 1.07047 mm        # h
  length: 4.28188 mm        # 4 h
particles:
  spacing: 53.5235 um       # h/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
open_boundaries:
  axis: x
  inlet:
    profile: womersley
    amplitude: 0.2 mm/s     # Re = 0.2 mm/s 2h / nu = 0.43
    period: 0.8 s
  outlet:
    pressure: 0 Pa
methods:
  viscosity: morris_1997
time:
  end: 4 s                  # 5 periods
output:
  interval: 0.1 s
validation:
  type: womersley_open
  tolerance: 0.02           # the periodic row's 2 % amplitude target
  phase_tolerance: 2 deg
  quick:
    particles.spacing: 107.047 um  # h/10
