# Steady low-Reynolds flow through a 75 % stenosis (cosine profile of Varghese et al. 2007,
# L_s = 2 D0) in a periodic 2D channel 40 um wide: the flow rate and the stenosis's excess pressure
# drop against the Stokes flow of the geometry (Re here is 0.03 or less): the local plane-Poiseuille
# law integrated along the channel (the long-wave or lubrication estimate, exact only as the wall
# slope -> 0) extended to 4th order in the slope (app/validation/lubrication.hpp), which the steep
# 75 % stenosis needs: there the long-wave law alone is 10 % low in resistance.
# In 2D the "area" is the channel width. The axisymmetric estimate of
# reference/stenosis_pressure_drop_estimates.csv is checked against the same code by the tests.
name: stenosis_lubrication_75_2d
dimension: 2
vessel:
  shape: channel
  radius: 20 um             # D0 = 40 um, the study's vessel
  length: 160 um            # 4 D0: the stenosis (2 D0) and 2 D0 of straight channel, periodic
  stenosis:
    area_reduction: 75 %
particles:
  spacing: 1 um             # R0/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1025 kg/m^3      # plasma
  dynamic_viscosity: 1.2 mPa*s
body_force:
  mean: [8.8 m/s^2, 0]      # mean speed 1 mm/s in the straight channel without stenosis
methods:
  viscosity: morris_1997
time:
  end: 2 ms                 # about 14 e-folding times R0^2/(2.47 nu) of the start-up
output:
  interval: 0.1 ms
validation:
  type: stenosis_lubrication
  tolerance: 0.05           # the estimate's own truncation (its last term) is 0.04 % / 0.8 % (25 / 75 %)
  quick:                     # R0/16 for 1 ms (7 e-foldings; 0.2 % from the 2 ms flow rate); R0/10 is
    particles.spacing: 1.25 um  # 9 % off at 75 % (docs/validation.md: the convergence)
    time.end: 1 ms
