# Dam break in 3D (the usual free-surface benchmark): a 0.3 m water column collapsing in a
# 0.8 x 0.3 x 0.5 m tank under gravity; Wendland C2, artificial viscosity, Fourtakas diffusion.
name: dam_break_3d
dimension: 3
domain:
  min: [0 m, 0 m, 0 m]
  max: [0.8 m, 0.3 m, 0.5 m]
particles:
  spacing: 20 mm
  kernel: wendland_c2
fluid:
  density: 1000 kg/m^3
  region:
    min: [0 m, 0 m, 0 m]
    max: [0.3 m, 0.3 m, 0.3 m]
gravity: [0, 0, -9.81 m/s^2]
walls:
  - side: z_min
  - side: x_min
  - side: x_max
  - side: y_min
  - side: y_max
methods:
  viscosity: artificial
  artificial_alpha: 0.1
  density_diffusion: fourtakas_2019
time:
  end: 1 s
output:
  interval: 0.05 s
