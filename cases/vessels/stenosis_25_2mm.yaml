# The dissertation's whole thrombus vessel (chapter 4, section 4.6: 2 mm long, 0.04 mm across,
# "about 1 million particles"): one 25 % (area) cosine stenosis in the middle of a periodic 2 mm
# tube, plasma, the 0.8 s pulsatile body force with the same mean flow as stenosis_25.yaml (the
# flow-rate target). Its 75 % twin is stenosis_75_2mm.yaml. This is the case for runs across ranks
# (issue 22, docs/scaling.md): `mpirun -np N build/hemosph run cases/vessels/stenosis_25_2mm.yaml`.
#
# Why so long: the throat's pressure field is set within a few diameters of it (Re = 0.07), which
# the 160 um segment of stenosis_25.yaml already holds; the 2 mm vessel is the reference's own
# geometry, for the runs with cells (issue 21), where 2 mm carries about 5300 red cells at a tube
# haematocrit of 0.2 and the cells far upstream are not the cells leaving the throat.
#
# Cost (`hemosph check cases/vessels/stenosis_25_2mm.yaml --ranks 2,4,8,16,32,64` on 2 cores
# of this machine): 960 012 particles (630 808 fluid, 329 204 in 3 wall layers), 1.06 GB;
# the acoustic step, raised to equal the viscous one, is 0.27 us, so the 2 ms window is 7343
# steps, 3.3 h on 2 cores (1.61 s a step), and one uncompressed period 2.94 million steps
# (55 days). Slabs along x: 2 ranks 480 006 particles each (+0.0 %) with a halo of 4138; 16 ranks 60
# 089 (+0.1 %) with a halo of 5660 (8.6 %); 64 ranks 15 168 (+1.1 %) with 5933 (35 %).
# Across nodes (docs/scaling.md, the model from measured per-rank costs, 32 cores a node on
# HDR100): 9.7 ms a step on 16 nodes (efficiency 0.90), so the 2 ms window in about 70 s.
# A short window on 2 ranks here: mpirun -np 2 build/hemosph run cases/vessels/stenosis_25_2mm.yaml
#   --set time.end=0.01ms (38 steps, about 1.5 min).
name: stenosis_25_2mm
dimension: 3
vessel:
  shape: tube
  radius: 20 um
  length: 2 mm
  stenosis:
    area_reduction: 25 %
  reference_pressure: 30 mmHg
particles:
  spacing: 1.6 um             # R0/12.5: about a million particles, as the reference had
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
  end: 2 ms                 # a window at peak forcing, as stenosis_75.yaml
output:
  interval: 0.1 ms
  probe_interval: 0.02 ms
