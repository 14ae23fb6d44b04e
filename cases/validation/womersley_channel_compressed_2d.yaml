# Time compression of a quasi-steady pulse, measured (body_force.time_compression): the microvessel
# regime of the stenosis study, a channel of half-width h = 17.84 um with water, alpha = 0.05 at the
# physical 0.8 s period, driven by f(t) = F (1 + 0.5 sin(omega t + 90 deg)) (mean plus a +-50 %
# pulse, like cases/vessels). The pulse runs 16x faster (period 50 ms, alpha' = 0.2) and the last
# simulated period is compared, phase for phase, with the exact Womersley flow at the physical
# alpha: the rows carry the SPH error and the compression's together. `hemosph check` predicts the
# compression's part (0.06 % flow-rate amplitude, 0.9 deg phase here); tools/compression_chart.py
# sweeps K from 1 to 256 and charts both (docs/time_compression.md).
name: womersley_channel_compressed_2d
dimension: 2
vessel:
  shape: channel
  radius: 17.8412 um        # h = 0.05 sqrt(nu / omega) at T = 0.8 s
  length: 10.7047 um        # 6 spacings, periodic
particles:
  spacing: 1.78412 um       # h/10
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
  sound_speed: 7.5 mm/s     # 10x the peak centre-line speed 1.5 U_C = 0.75 mm/s (Eq. 3-19)
body_force:
  mean: [3.1416 m/s^2, 0]       # U_C = F h^2 / (2 nu) = 0.5 mm/s, Re = 0.018
  amplitude: [1.5708 m/s^2, 0]
  period: 0.8 s                 # physical
  phase: 90 deg
  time_compression: 16          # simulated period 50 ms
methods:
  viscosity: morris_1997
  implicit_viscosity: true      # the explicit viscous limit (0.4 us) would be 70x below the acoustic one
time:
  end: 0.1 s                # two simulated periods (the start-up transient lasts h^2/(2.47 nu) = 0.13 ms)
output:
  interval: 10 ms
validation:
  type: womersley
  tolerance: 0.02
  phase_tolerance: 2 deg
