# The thrombus study of the dissertation, chapter 4: a 75 % (cross-section area) stenosis in a
# blood vessel of diameter 40 um, plasma-like fluid, driven by the 0.8 s pulsatile body force
# f(t) = f_mean + f_amp sin(2 pi t / T + 90 deg). Full resolution.
#
# What is modelled and why: a periodic segment 4 diameters long (the cosine stenosis of Varghese et
# al. 2007, L_s = 2 D, and one diameter of straight vessel on each side) stands for a long vessel
# with a train of stenoses; the wall pressure field around one throat is what the study reports,
# and it is set within a couple of diameters of the throat at this Reynolds number (Re = 0.07).
# Cost: the explicit viscous limit, 0.125 h^2/nu, sets dt = 0.7 us at dp = 2.5 um, so one 0.8 s
# period would take 1.2 million steps (about a day on 2 cores; `hemosph check` prints it). The
# flow is quasi-steady (Womersley number 0.05: it follows the forcing within 0.3 ms), so this case
# runs a window of the period starting at peak forcing (phase 90 deg). The whole period:
# --set body_force.time_compression=64 --set time.end=12.5ms (predicted error under 1 %, about
# 22 min; docs/time_compression.md). Wall pressure is reported as absolute pressure with the
# outlet at 30 mmHg.
name: stenosis_75
dimension: 3
vessel:
  shape: tube
  radius: 20 um
  length: 160 um
  stenosis:
    area_reduction: 75 %
  reference_pressure: 30 mmHg
particles:
  spacing: 2.5 um             # R0/8: the throat of the 75 % case holds 4 particles in radius
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1025 kg/m^3      # plasma
  dynamic_viscosity: 1.2 mPa*s
body_force:
  mean: [46.8 m/s^2, 0, 0]       # a mean speed of 2 mm/s in the same vessel without stenosis
  amplitude: [23.4 m/s^2, 0, 0]  # +-50 % over the heartbeat
  period: 0.8 s
  phase: 90 deg                  # the run starts at peak forcing
  target_mean_velocity: 2 mm/s  # the same flow through both stenoses: the force is scaled to carry it
methods:
  viscosity: morris_1997
  wall_model: adami_2012         # wall pressure follows the fluid's (docs/wall_models.md)
time:
  end: 2 ms                 # a window of the period at peak forcing; see the cost note above
output:
  interval: 0.05 ms
  probe_interval: 0.01 ms
