# Hydrostatic water column at rest in a 2D tank: tests the wall model. The pressure of the first
# layer of dynamic boundary particles under the fluid is compared with rho g (H + dp/2) (the layer
# lies dp/2 below the wall surface), and the total vertical force on the walls with the fluid's weight.
# Both are averaged over the second half of the run, after the start-up oscillation has decayed.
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
  # sound speed: automatic, 10 sqrt(2 g H) = 28 m/s (Eq. 3-19)
gravity: [0, -9.81 m/s^2]
walls:
  - side: y_min
  - side: x_min
  - side: x_max
methods:
  viscosity: artificial
  artificial_alpha: 0.1
  density_diffusion: fourtakas_2019
time:
  end: 2 s
output:
  interval: 0.1 s
validation:
  type: hydrostatic
  # Plain dynamic boundary particles overpredict the wall pressure: the fluid keeps a gap of about
  # one spacing from the wall and the free surface adds a pressure offset of the order of rho g h.
  # Measured: 7.4 % at H/20, 3.9 % at H/40, 3.4 % at H/80 (docs/validation.md); the improved wall
  # models of the vessel issue are to tighten this.
  tolerance: 0.05
  force_tolerance: 0.001    # total wall force = fluid weight holds exactly in equilibrium; the rest is sloshing
  quick:
    particles.spacing: 10 mm  # H/40
