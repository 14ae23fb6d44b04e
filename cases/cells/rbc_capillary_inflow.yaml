# Red blood cells entering a 10 um capillary through its inlet and leaving through its outlet: a
# vessel with open ends instead of a periodic segment, so the number of cells in it is the flow's.
# Plasma enters at x = 0 with a parabolic profile of mean speed 1 mm/s and leaves at x = L into
# 30 mmHg absolute; the cells come from a reservoir packed at the discharge haematocrit 0.2 (8 cells
# in a periodic column of the inlet's radius, seeded, turned about the axis on each pass), conveyed
# at the inlet's mean speed: one cell per 5.8 um of inflow, about one every 5.8 ms here. Each enters
# whole just past the inlet plane, taking the fluid out of its place; a cell whose leading node
# reaches the outlet leaves there (parked past the outlet, its place refilled with fluid;
# app/cells/cell_inflow.hpp).
# Outputs: cell_inflow.csv (cells in the vessel, entered, left, the discharge haematocrit delivered
# at the inlet and measured at the outlet), cells.csv, cells.xdmf (parked spares sit past the
# outlet), vessel.csv.
#
# What is modelled and why: the validated capillary of rbc_capillary.yaml (0.8 um spacing, 12
# across, the 252-vertex cell, inertia x 5 at Reynolds 0.085), 16 um long; cells.gap 1.2 um keeps
# the reservoir's rims 1.5 spacings off the wall (at one spacing, 0.8 um, a tilted cell entering
# pressed fluid through the wall in 0.8 ms). Cost: the membrane's step (0.52 us) sets the step;
# 8.2 min for 20 ms on 2 cores (38 039 steps). Measured: 4 cells in (at 0.2, 5.0, 11.2, 15.4 ms),
# 3 out (5.6, 12.8, 17.6 ms), discharge haematocrit 0.224 delivered, 0.198 at the outlet
# (docs/open_boundaries.md).
# Scheme: weakly compressible SPH (symplectic) with the marker coupling: open boundaries and cells
# through an inlet need it (isph takes no open ends; docs/open_boundaries.md).
name: rbc_capillary_inflow
dimension: 3
vessel:
  shape: tube
  radius: 5 um
  length: 16 um
  reference_pressure: 30 mmHg   # the outlet's absolute pressure
particles:
  spacing: 0.8 um
  smoothing_ratio: 1.3
  kernel: wendland_c2
fluid:
  density: 1025 kg/m^3          # plasma
  dynamic_viscosity: 1.2 mPa*s
  inertia_scale: 5
open_boundaries:
  axis: x
  inlet:
    profile: parabolic
    mean_speed: 1 mm/s
  outlet:
    pressure: 0 Pa              # gauge: the rest pressure, 30 mmHg absolute
methods:
  viscosity: morris_1997
time:
  end: 20 ms
  cfl_viscous: 0.125            # as rbc_capillary (docs/stability.md)
cell:
  vertices: 252
  shear_modulus: 5.5 uN/m
  membrane_viscosity: 0 N*s/m
cells:
  gap: 1.2 um
  inflow:
    discharge_haematocrit: 0.2
    seed: 1
output:
  interval: 1 ms
  probe_interval: 0.2 ms
