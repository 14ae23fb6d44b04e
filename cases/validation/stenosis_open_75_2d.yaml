# The 75 % stenosis of stenosis_lubrication_75_2d (cosine profile of Varghese et al. 2007, L_s = 2 D0,
# a 2D channel 40 um wide) with open ends instead of a periodic segment: plasma enters through an
# inlet buffer with the developed parabola of mean speed 0.2 mm/s (about the periodic case's flow)
# and leaves through an outlet buffer at 0 Pa gauge (docs/open_boundaries.md). The pressure drop
# between the middles of the straight parts up- and downstream against the Stokes flow of the
# geometry at that flow rate (the extended lubrication estimate of the periodic row).
name: stenosis_open_75_2d
dimension: 2
vessel:
  shape: channel
  radius: 20 um             # D0 = 40 um, the study's vessel
  length: 160 um            # the stenosis (2 D0) and 1 D0 of straight channel at each end
  stenosis:
    area_reduction: 75 %
particles:
  spacing: 1 um             # R0/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1025 kg/m^3      # plasma
  dynamic_viscosity: 1.2 mPa*s
open_boundaries:
  axis: x
  inlet:
    profile: parabolic
    mean_speed: 0.2 mm/s
  outlet:
    pressure: 0 Pa
methods:
  viscosity: morris_1997
time:
  end: 2 ms                 # about 14 e-folding times R0^2/(2.47 nu) of the start-up
output:
  interval: 0.1 ms
validation:
  type: stenosis_open
  tolerance: 0.05           # the issue's 5 %; the estimate's own truncation is 0.8 % at 75 %
  quick:
    particles.spacing: 1.25 um  # R0/16, as the periodic row's quick variant
    time.end: 1 ms
