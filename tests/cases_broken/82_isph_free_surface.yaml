# expect: methods.integrator: isph needs a domain closed by walls or periodic sides, and y_max is open
# An incompressible run of a tank with an open top: its free surface would need a pressure condition
# isph does not hold yet (docs/isph.md), so it is refused instead of run without one.
name: hydrostatic_2d
dimension: 2
domain:
  min: [0 m, 0 m]
  max: [0.2 m, 0.5 m]       # 0.1 m of air above the free surface
particles:
  spacing: 5 mm             # H/80
  smoothing_ratio: 1.3
  kernel: wendland_c2
fluid:
  density: 1000 kg/m^3
  region:
    min: [0 m, 0 m]
    max: [0.2 m, 0.4 m]     # H = 0.4 m of water
gravity: [0, -9.81 m/s^2]
walls:
  - side: y_min
  - side: x_min
  - side: x_max
methods:
  integrator: isph
  viscosity: artificial
  artificial_alpha: 0.1
time:
  end: 2 s
output:
  interval: 0.1 s
validation:
  type: hydrostatic
  tolerance: 0.05
  force_tolerance: 0.001    # total wall force = fluid weight holds exactly in equilibrium; the rest is sloshing
  quick:
    particles.spacing: 10 mm  # H/40
