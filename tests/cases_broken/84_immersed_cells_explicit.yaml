# expect: cells.coupling: immersed_boundary is the creeping-flow coupling: it needs methods.integrator: isph
# Inertia-free immersed-boundary membranes under the weakly compressible scheme, whose step is
# acoustic: the marker coupling serves there (docs/isph.md).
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
  coupling: immersed_boundary
  at:
    - center: [8 um, 0, 0]
      axis: [1, 0, 0]            # the disc faces the flow
output:
  interval: 0.5 ms
  probe_interval: 0.05 ms
