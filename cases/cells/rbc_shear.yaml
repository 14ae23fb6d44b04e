# One red blood cell in simple shear flow (plane Couette between sliding walls): tank-treading at a
# high shear rate (capillary number mu gamma a / mu_s ~ 0.85), tumbling at a low one (run with
# --set cell.modulus_scale=100 and --set validation.regime=tumbling: every elastic modulus x 100 at
# the same shear rate is the cell at 10 1/s, capillary number 0.0085, run 100 times faster; in
# Stokes flow only the capillary number and the strain gamma t matter). Reported: the regime, the
# membrane rotation frequency f / gamma, and in tumbling the period against Jeffery's (1922) for an
# oblate spheroid of the cell's aspect ratio.
#
# What is modelled and why: a periodic box 16 x 12 x 12 um, walls 12 um apart (the cell's diameter
# plus 2 um each side: wall effects of order (a/H)^2 remain and are stated), the plasma at 0.5 um.
# The interior is empty (viscosity ratio 0, where real cytoplasm gives ~5): the tumbling-to-tank-
# treading transition of a real cell lies at higher shear rates than this model's; --set
# cell.interior=cytoplasm fills it with particles of 6 mPa s (ratio 5), which slows the membrane. Membrane
# viscosity off. Cost: `hemosph check` (the Reynolds number of the wall speed over the gap bounds the
# inertia scaling; the central form's 3D viscous step): 7.2 h here, about 1 h at 0.8 um with
# 252 vertices (the command under validation); neither is in the default test suite.
# Scheme: weakly compressible SPH (symplectic) with the marker coupling, the validated one; the
# immersed-boundary cells of the incompressible scheme are not validated yet (docs/isph.md).
name: rbc_shear
dimension: 3
domain:
  min: [0, -6 um, 0]
  max: [16 um, 6 um, 12 um]
  periodic: [x, z]
walls:
  - side: y_min
    velocity: [-6 mm/s, 0, 0]
  - side: y_max
    velocity: [6 mm/s, 0, 0]
particles:
  spacing: 0.5 um
  smoothing_ratio: 1.3
  kernel: wendland_c2
fluid:
  density: 1025 kg/m^3
  dynamic_viscosity: 1.2 mPa*s
  initial_shear_rate: 1000 s^-1     # the Couette profile of the walls from the start
  inertia_scale: 1.5                # Reynolds (wall speed x gap) 0.09
methods:
  viscosity: monaghan_2005          # the membrane's rotation is a torque balance: angular momentum conserved
time:
  end: 12 ms                        # 12 strain units
  cfl_viscous: 0.4                  # the central form's factor 1/(2(D+2)) included; its 3D stable value (docs/stability.md)
cell:
  vertices: 500
  shear_modulus: 5.5 uN/m
  membrane_viscosity: 0 N*s/m
cells:
  at:
    - center: [8 um, 0, 6 um]
      axis: [1, 1, 0]               # the disc inclined 45 deg in the shear plane
output:
  interval: 0.5 ms
  probe_interval: 0.05 ms
validation:
  type: rbc_shear
  regime: tank-treading
  full_only: true                   # hours: `hemosph validate --full`; coarser, about an hour:
                                    # hemosph run cases/cells/rbc_shear.yaml --set particles.spacing=0.8um --set cell.vertices=252
