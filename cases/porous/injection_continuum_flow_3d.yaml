# The 3D hollow-microneedle injection's flow (issue 23) with the dermis as a Darcy-Brinkman
# continuum: a resolved matrix of spheres at porosity 0.5 needs grains of ~9 spacings on a lattice
# denser than the cubic one (2.2 million particles for this cell at 10 um), so the pores are not
# resolved here; injection_continuum_flow_2d.yaml tests the same continuum against the resolved 2D
# matrix. One needle of a square array 0.8 mm apart (a periodic 0.8 x 0.8 mm cell), the drug solution
# injected at the tips' depth z = 3.4 mm (the skin surface at 4 mm) at 23 um/s superficial
# (1.5e-11 m^3/s = 0.88 uL/min per needle) down to an outlet 4 mm under the surface at 0 Pa gauge.
# K = eps^3 d^2 / (180 (1 - eps)^2) (Kozeny-Carman) for grains of the 2D matrix's size, d = 160 um:
# 7.11e-11 m^2 (the 2D matrix measured 7.98e-11). With the flow rate prescribed K sets the injection
# pressure (1.1 Pa here), not the velocity the drug rides. 4300 particles at 80 um, about 0.5
# minutes on 2 cores (`hemosph check`). Density diffusion off, as in the 2D twin.
name: injection_continuum_flow_3d
dimension: 3
domain:
  min: [-0.4 mm, -0.4 mm, 0 mm]
  max: [0.4 mm, 0.4 mm, 3.4 mm]
  periodic: [x, y]
porous_medium:
  permeability: 7.11e-11 m^2   # Kozeny-Carman for spheres of 160 um at porosity 0.5
  porosity: 0.5                # Table 3-1; the drug moves in the pores at the Darcy velocity over it
particles:
  spacing: 80 um               # any spacing carries the Darcy plug (linear pressure, no walls)
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 999 kg/m^3          # the drug solution, Table 3-1
  kinematic_viscosity: 1.001e-6 m^2/s
  sound_speed: 4 m/s           # the pressure settles over 3.7 ms (`hemosph check`)
open_boundaries:
  axis: z
  inlet:
    side: max
    profile: uniform
    mean_speed: 23 um/s
  outlet:
    pressure: 0 Pa
methods:
  viscosity: morris_1997
  density_diffusion: none
time:
  end: 30 ms                   # 7 settling times: the flow within 0.1 % of its steady state
output:
  interval: 5 ms
