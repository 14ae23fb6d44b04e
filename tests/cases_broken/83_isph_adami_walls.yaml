# expect: methods.wall_model: must be dynamic with methods.integrator: isph
# The Adami wall model under the incompressible scheme: its pressure solve imposes the Adami wall
# pressure itself, on dynamic boundary particles (docs/isph.md).
name: poiseuille_2d_isph
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [0.3 mm, 1 mm]
  periodic: [x]
particles:
  spacing: 50 um            # L/20
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
body_force:
  mean: [2.0e-4 m/s^2, 0]
walls:
  - side: y_min
  - side: y_max
methods:
  integrator: isph
  viscosity: morris_1997
  implicit_viscosity: true
  shifting: lind_2012
  wall_model: adami_2012
time:
  end: 1.5 s
  max_step: 7.5 ms
output:
  interval: 0.075 s
