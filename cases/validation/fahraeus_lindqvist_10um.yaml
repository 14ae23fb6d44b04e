# Red cells in a 10 um tube at a tube haematocrit of 0.22: the Fahraeus-Lindqvist effect. The cells,
# packed at random orientations by growth (cells.packing), line up and deform in the flow; the
# suspension's apparent viscosity (its pressure gradient per mean velocity over the plasma's in the
# same tube, from a reference run without the cells) is compared with the in-vitro fit of Pries,
# Neuhaus & Gaehtgens (1992) at the discharge haematocrit the run measures (docs/validation.md).
#
# What is modelled and why: a periodic tube segment 16 um long (two cell diameters: 3 cells at
# 0.22, packed by rigid growth alone; 0.3 needs the cells inflated to fit),
# plasma at 0.5 um, the validated membrane model with its viscosity off (the steady apparent
# viscosity does not depend on it), a mean velocity of 1 mm/s held by the flow-rate controller: the
# pseudo-shear rate U/D = 100 1/s is in the fit's high-shear range (>= 50 1/s). Creeping flow
# (Re 0.017): inertia scaled 5-fold (Re 0.085), as in rbc_capillary.yaml. Cost: `hemosph check`
# (82 min at full resolution) plus the plasma reference run before it (10 min; 1 min quick); the
# quick variant (0.8 um, 252-vertex cells) takes about 12 minutes in all.
# Status: the row FAILS (docs/validation.md): 0.31 against 1.20 quick, still transient at 0.5 um.
# Under test: the membrane barrier with a wider kernel, --set cells.barrier_range=0.8
# --set particles.smoothing_ratio=1.5, gives 1.00 / 1.06 / 1.24 against 1.19 / 1.24 / 1.21 quick
# (seeds 1-3: -16, -15, +2 %; not yet at 0.5 um); with vessel.length=32um (six cells) 1.06 / 1.02
# against 1.205 / 1.197 (-12, -15 %): the cells' excess viscosity is a third of the fit's.
name: fahraeus_lindqvist_10um
dimension: 3
vessel:
  shape: tube
  radius: 5 um
  length: 16 um
particles:
  spacing: 0.5 um
  smoothing_ratio: 1.3
  kernel: wendland_c2
fluid:
  density: 1025 kg/m^3          # plasma
  dynamic_viscosity: 1.2 mPa*s
  inertia_scale: 5
body_force:
  mean: [384 m/s^2, 0, 0]       # the plasma's G = 8 mu U / R^2; the controller raises it for the cells
  target_mean_velocity: 1 mm/s
methods:
  viscosity: morris_1997
time:
  end: 30 ms
  cfl_viscous: 0.125
cell:
  vertices: 500
  shear_modulus: 5.5 uN/m
  membrane_viscosity: 0 N*s/m
cells:
  haematocrit: 0.22
  seed: 1
output:
  interval: 1 ms
  probe_interval: 0.1 ms
validation:
  type: fahraeus_lindqvist
  tolerance: 0.15               # the issue's bound; the fit's own scatter at 10 um is about +-10 %
  quick:
    particles.spacing: 0.8 um
    cell.vertices: 252
