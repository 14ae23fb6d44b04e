# One red blood cell in a 10 um capillary (Poiseuille flow of plasma): the cell, placed on the axis
# with its disc facing the flow, folds into a steady parachute (or a slipper, if it drifts off the
# axis) and travels faster than the mean flow. Outputs: cells.csv (centroid, velocity, shape per
# probe), cells.xdmf (the membrane over time), probes.csv.
#
# What is modelled and why: a periodic capillary segment two cell diameters long (the cell meets
# its own periodic image 16 um ahead: a train of cells at a tube haematocrit of 7 %), the
# plasma resolved at 0.5 um (20 spacings across, the cell's rim 4 spacings thick). Membrane: the
# validated stretch model (docs/cells.md), membrane viscosity off (its measured 1e-6 N s/m relaxes
# shapes over 0.2 s, far longer than this run; its effect on the steady shape is nil).
# Cost: creeping flow (Re 0.017) lets the inertia be scaled (fluid.inertia_scale: Reynolds 0.085,
# still creeping), which lengthens the explicit viscous step 5-fold; `hemosph check` prints the rest.
# Scheme: weakly compressible SPH (symplectic) with the marker coupling, the validated one. The
# creeping flow would suit incompressible SPH with inertia-free membranes (rbc_capillary_isph.yaml),
# but those are not validated yet (docs/isph.md: V/U 16 % below this scheme at 0.8 um and 10 % at
# 0.5 um, a leak, and a cell-mode step bound that leaves little gain in cost); `hemosph check`
# prints what isph would step.
name: rbc_capillary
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
  mean: [384 m/s^2, 0, 0]       # G = 8 mu U / R^2 for a mean speed of 1 mm/s without the cell
  target_mean_velocity: 1 mm/s
methods:
  viscosity: morris_1997        # the cell does not rotate here; the central form's 12x shorter step buys nothing
time:
  end: 30 ms                    # the shape still creeps at 10 ms (axial extent +3 % in 3 ms)
  cfl_viscous: 0.125            # 0.2 ran 10 ms here, but let fluid into the wall at 14 ms at 0.8 um (docs/stability.md)
cell:
  vertices: 500
  shear_modulus: 5.5 uN/m
  membrane_viscosity: 0 N*s/m
cells:
  at:
    - center: [8 um, 0, 0]
      axis: [1, 0, 0]            # the disc faces the flow
output:
  interval: 0.5 ms
  probe_interval: 0.05 ms
validation:
  type: rbc_capillary
  tolerance: 0.02               # steady shape: the mean axial extent drifts < 2 % across the last 30 %
  quick:                        # 0.8 um spacing (12 across the tube; at 1 um fluid is pressed through
    particles.spacing: 0.8 um   # the 1-spacing gap between rim and wall), 252-vertex cell, ~4 min
    cell.vertices: 252
    time.end: 30 ms             # the axial extent overshoots (5.15 um at 9.7 ms) and relaxes (4.92 at 14.7)
    output.probe_interval: 0.1 ms
