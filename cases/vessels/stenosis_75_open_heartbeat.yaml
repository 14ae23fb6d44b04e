# A whole heartbeat of the thrombus study's 75 % stenosis with a real inlet and outlet
# (stenosis_75_open.yaml over the 0.8 s period instead of a 2 ms window): plasma enters the 40 um
# tube at x = 0 with the pulsatile inflow, mean speed 2 mm/s +-50 %, Womersley's profile, and leaves
# into 30 mmHg absolute, so the wall pressure over the cycle is absolute.
# Cost: uncompressed, the explicit step is 0.8 us (sound, c0 = 2 m/s for the 1 % density rule of the
# 40 Pa drop) and the physical 0.8 s 10^6 steps (`hemosph check`: hours). The flow is quasi-steady
# (Womersley R sqrt(omega / nu) = 0.052), so the inflow's pulse runs 90 times faster
# (open_boundaries.inlet.time_compression; alpha 0.052 -> 0.49, under the 0.5 bound; `hemosph check`
# predicts 1.3 % error of the Womersley response): one heartbeat is 8.9 ms of simulated time. At
# that pace the open column's compliance would delay the outflow (docs/time_compression.md): the
# automatic sound speed rises to 12 m/s to hold that lag to 0.01 rad, the step to 0.13 us: 68 000
# steps, about 14 minutes on 2 cores at 4 um (this file), about an hour at 2.5 um
# (--set "particles.spacing=2.5 um"). Probes carry the physical time and the cycle's phase; the
# first 0.3 ms (R^2 / nu, the start from rest; 27 ms of the physical cycle) is the start-up.
# tools/plot_open_heartbeat.py draws the wall pressure over the cycle with tube_open_heartbeat.yaml.
name: stenosis_75_open_heartbeat
dimension: 3
vessel:
  shape: tube
  radius: 20 um
  length: 160 um
  stenosis:
    area_reduction: 75 %
  reference_pressure: 30 mmHg   # the outlet's absolute pressure
particles:
  spacing: 4 um               # R0/5 (R0/8: 2.5 um, as stenosis_75_open)
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1025 kg/m^3      # plasma
  dynamic_viscosity: 1.2 mPa*s
open_boundaries:
  axis: x
  inlet:
    profile: womersley
    mean_speed: 2 mm/s
    amplitude: 1 mm/s        # +-50 % over the heartbeat
    period: 0.8 s
    time_compression: 90     # run as 8.89 ms
  outlet:
    pressure: 0 Pa           # gauge: the rest pressure, 30 mmHg absolute
methods:
  viscosity: morris_1997
time:
  end: 8.8889 ms            # one heartbeat (0.8 s / 90)
output:
  interval: 0.5 ms
  probe_interval: 0.02 ms   # 444 probes over the cycle (1.8 ms of physical time apart)
