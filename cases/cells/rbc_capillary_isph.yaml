# rbc_capillary (one red cell in a 10 um capillary, Poiseuille flow of plasma at 1 mm/s) in creeping
# flow without sound and without inertia scaling: incompressible SPH (docs/isph.md) with the
# inertia-free immersed-boundary membrane (cells.coupling: immersed_boundary). The nodes move with
# the plasma's velocity interpolated at them, the membrane's forces are spread onto the plasma that
# fills the cell on both sides (viscosity ratio 1), and the node drag is linearly implicit, so the
# step is set neither by sound nor by node mass; what bounds it is the cell-scale shape mode that
# the global area modulus holds, 3 mu R / ka = 2.3e-6 s (measured: this capillary runs at up to 8x
# that, but the 75 % stenosis with three cells sent a particle through its wall at 2x and 4x).
# Why this scheme here: Re = 0.017, the flow is inertia-free; the marker scheme
# (cases/cells/rbc_capillary.yaml) needs its inertia scaled 5x for a 5.4e-7 s step at 0.8 um.
# Shifting (Lind 2012, kept tangential to the membrane) and the density relaxation of the pressure
# equation keep the particles ordered next to the membrane, where the spread forces and the
# pressure jump across it let them clump (density error 0.77 and a particle through the wall at
# 22 ms without the relaxation).
# Status: runs, not validated, not yet much faster. At 0.8 um / 252 vertices `hemosph check`
# estimates 8.6 min for the 30 ms (the marker case 9.9 min); the cell comes out at V/U = 1.23 at
# 0.8 um and 1.33 at 0.5 um against the marker scheme's 1.47, and the membrane still lets fluid out
# (13 % of the interior particles by 30 ms at 0.8 um, none in, with the fluid beside the membrane
# moving with the nodes' field; 37 % out and 22 % in without). Measurements and next steps:
# docs/isph.md.
name: rbc_capillary_isph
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
  density: 1025 kg/m^3          # plasma, not scaled
  dynamic_viscosity: 1.2 mPa*s
body_force:
  mean: [384 m/s^2, 0, 0]       # G = 8 mu U / R^2 for a mean speed of 1 mm/s without the cell
  target_mean_velocity: 1 mm/s
methods:
  integrator: isph
  implicit_viscosity: true
  viscosity: morris_1997
  shifting: lind_2012
  pressure_density_relaxation: 0.05
time:
  end: 30 ms
cell:
  vertices: 500
  shear_modulus: 5.5 uN/m
  membrane_viscosity: 0 N*s/m
  interior: fluid               # the immersed boundary's: the plasma fills the cell
cells:
  coupling: immersed_boundary
  at:
    - center: [8 um, 0, 0]
      axis: [1, 0, 0]            # the disc faces the flow
output:
  interval: 0.5 ms
  probe_interval: 0.05 ms
