# Steady low-Reynolds flow through the 75 % (area) axisymmetric cosine stenosis of Varghese et al.
# (2007), L_s = 2 D0, in a periodic tube of the study's diameter D0 = 40 um (Re 0.004): the flow
# rate and the stenosis's excess pressure drop against the Stokes flow of the geometry, the
# long-wave estimate of reference/stenosis_pressure_drop_estimates.csv (32 int [(R0/R)^4 - 1]
# d(x/D0) mu U / D0) extended to 4th order in the wall slope (app/validation/lubrication.hpp; the
# long-wave law alone is 6 % low in resistance here). Measured at R0/8 (the throat 4 particles in
# radius): 9.1 % / 11.7 % off (flow rate / excess pressure drop), converging at about second order
# (R0/5: 21 / 24 %, R0/10: 5.4 / 7.2 %, R0/12: 4.0 / 5.3 %, 45 min on one thread): 5 % in both needs
# about R0/14 (1.5 h, not run), so at R0/8 this case fails its rows (docs/validation.md).
name: stenosis_lubrication_75_tube
dimension: 3
vessel:
  shape: tube
  radius: 20 um
  length: 160 um            # 4 D0, periodic
  stenosis:
    area_reduction: 75 %
particles:
  spacing: 2.5 um           # R0/8
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1025 kg/m^3
  dynamic_viscosity: 1.2 mPa*s
body_force:
  mean: [8.8 m/s^2, 0, 0]
methods:
  viscosity: morris_1997
time:
  end: 2 ms
output:
  interval: 0.1 ms
validation:
  type: stenosis_lubrication
  tolerance: 0.05
  # About 5 min on 2 cores: only with `hemosph validate --full`. It cannot be shortened: the
  # acoustic modes along the tube decay with nu (2 pi / L)^2, an e-folding time of 0.55 ms (at
  # 0.6 ms the flow rate still drifted by 1 % and read 5.2 % high).
  full_only: true
