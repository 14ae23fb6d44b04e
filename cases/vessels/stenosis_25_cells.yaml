# Red blood cells through a 25 % (area) stenosis of a capillary, under the 0.8 s pulsatile forcing:
# the thrombus study of the dissertation (chapter 4) at the scale where the cells matter. Outputs:
# wall pressure and shear along the vessel (vessel.csv, wall_profile.csv, as the cell-free
# stenosis cases), every cell's deformation index and position over time (cells.csv), the cells
# upstream and downstream of the throat and the net number that passed it (cell_traffic.csv), the
# membranes over time (cells.xdmf with the fluid's snapshots.xdmf).
#
# What is modelled and why (model no more than the scene needs):
# - A capillary of diameter 10 um, not the 40 um vessel of the cell-free cases: a red cell is 2 um
#   thick and needs a fluid spacing of 0.5 um (its membrane vertices are the fluid's moving wall);
#   the 40 um vessel would take 2.4 million particles at that spacing. At 10 um the cells fill the
#   lumen and the throat (8.7 um wide here) narrows their path: the congestion the study asks about.
# - A periodic segment 2 diameters long (the cosine stenosis of Varghese et al. 2007 over one
#   diameter, one diameter of straight vessel) with 3 cells: a train of cells through a train of
#   stenoses, at a tube haematocrit of 0.22 (75 %) / 0.17 (25 %) of the lumen (`hemosph check`).
# - The pulse: the physical 0.8 s cycle compressed 40-fold (a 20 ms period). The flow is
#   quasi-steady (Womersley 0.04) and the cells respond within mu D / mu_s = 1.7 ms, a tenth of the
#   compressed period (membrane viscosity off; `hemosph check` refuses a faster pulse). One
#   compressed period = one heartbeat: cells through the throat per cycle = passed_throat at the end.
# - Creeping flow: inertia scaled 1.9-fold (fluid.inertia_scale), the Reynolds number of the peak
#   speed at the throat stays at 0.1 (the limit fluid.max_scaled_reynolds allows).
# Cost: `hemosph check` prints it (about 2.5 h on 2 cores for the whole cycle). The quick variant
# (stenosis_25_cells_quick.yaml: 0.8 um spacing, 252-vertex cells, a 4 ms window) takes minutes.
# Scheme: weakly compressible SPH (symplectic) with the marker coupling, the validated one, and
# the pulse compressed; the immersed-boundary cells of the incompressible scheme, which would lift
# the acoustic step, are not validated yet (docs/isph.md).
name: stenosis_25_cells
dimension: 3
vessel:
  shape: tube
  radius: 5 um
  length: 20 um
  stenosis:
    area_reduction: 25 %
    length: 10 um
    center: 10 um
  reference_pressure: 30 mmHg
particles:
  spacing: 0.5 um
  smoothing_ratio: 1.3
  kernel: wendland_c2
fluid:
  density: 1025 kg/m^3              # plasma
  dynamic_viscosity: 1.2 mPa*s
  inertia_scale: 1.9                # Reynolds 0.1 at the throat's peak speed (check)
body_force:
  mean: [400 m/s^2, 0, 0]
  amplitude: [200 m/s^2, 0, 0]      # +-50 % over the heartbeat
  period: 0.8 s
  phase: 90 deg                     # starts at peak forcing
  time_compression: 40
  target_mean_velocity: 0.5 mm/s    # capillary speeds; the same mean flow through both stenoses
methods:
  viscosity: morris_1997            # cells do not rotate freely here; see rbc_capillary.yaml
  wall_model: dynamic
time:
  end: 20 ms                        # one compressed cycle = one heartbeat
  cfl_viscous: 0.125                # 0.2 went unstable in the quick 75 % throat (3 spacings in radius) at 0.36 ms
cell:
  vertices: 500
  shear_modulus: 5.5 uN/m
  membrane_viscosity: 0 N*s/m
cells:
  at:                               # three cells on the axis facing the flow, in the straight part
    - center: [16.3 um, 0, 0]       # (random placement cannot fit a 7.8 um disc into the 10 um
      axis: [1, 0, 0]               # tube at random orientations)
    - center: [19.6 um, 0, 0]
      axis: [1, 0, 0]
    - center: [2.9 um, 0, 0]
      axis: [1, 0, 0]
output:
  interval: 1 ms
  probe_interval: 0.1 ms
