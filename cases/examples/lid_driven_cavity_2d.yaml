# Lid-driven cavity at Re = 100 (the classic benchmark of Ghia, Ghia & Shin 1982): water in a
# closed 1 mm square box whose top wall slides at 0.1 m/s. A newcomer's first case: walls on all
# four sides, one of them moving along itself.
name: lid_driven_cavity_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1 mm, 1 mm]
particles:
  spacing: 20 um            # 50 x 50
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
walls:
  - side: y_min
  - side: x_min
  - side: x_max
  - side: y_max
    name: lid
    velocity: [0.1 m/s, 0]
methods:
  viscosity: morris_1997
  wall_model: adami_2012
time:
  end: 0.1 s                # 10 lid passages of the box
output:
  interval: 5 ms
