# A plane channel with a real inlet and outlet (docs/open_boundaries.md): plasma-like fluid between
# walls 1 mm apart, fed through an inlet buffer with Womersley's profile of a tabulated 0.8 s
# heartbeat of the mean speed (heartbeat_mean_speed.csv: systolic peak 3.2 mm/s, a short reversal),
# and drained through an outlet buffer held at the background pressure (gauge 0; pressures are
# relative in the weakly compressible fluid). Particles are created at the inlet and removed past the outlet;
# the probes show the flow and the wall forces over two beats. About 1.5 minutes on 2 cores (the
# sound speed follows the waveform's sixth harmonic: `hemosph check`).
name: open_channel_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [3 mm, 1 mm]
particles:
  spacing: 50 um            # H/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1025 kg/m^3      # plasma
  kinematic_viscosity: 1.2e-6 m^2/s
walls:
  - side: y_min
  - side: y_max
open_boundaries:
  axis: x
  inlet:
    profile: womersley      # alpha = 0.5 mm sqrt(omega / nu) = 1.3: each harmonic its own profile
    waveform: heartbeat_mean_speed.csv
    period: 0.8 s
  outlet:
    pressure: 0 Pa
methods:
  viscosity: morris_1997
time:
  end: 1.6 s                # two heartbeats
output:
  interval: 0.05 s
