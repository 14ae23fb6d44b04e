# A whole heartbeat of the straight 40 um tube with a real inlet and outlet (tube_open.yaml over the
# 0.8 s period): the reference vessel for stenosis_75_open_heartbeat.yaml, the same inflow, outlet,
# length and time compression (90: one heartbeat in 8.9 ms of simulated time; c0 = 6.5 m/s for the
# compliance rule, 36 000 steps, about 7 minutes on 2 cores at 4 um). Quasi-steady
# Poiseuille gives the drop 8 mu U(t) L / R^2 over the 160 um: 3.8 Pa at the trough (1 mm/s) to
# 11.5 Pa at the peak (3 mm/s) above 30 mmHg. tools/plot_open_heartbeat.py draws both vessels.
name: tube_open_heartbeat
dimension: 3
vessel:
  shape: tube
  radius: 20 um
  length: 160 um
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
