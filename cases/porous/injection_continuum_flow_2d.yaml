# The flow of injection_flow_2d.yaml with the dermis as a continuum (Darcy-Brinkman) instead of
# resolved grains (issue 23): the same needle cell of the array (one needle per 0.8 mm periodic cell
# along x), the same injection at the tips' depth y = 3.4 mm (23 um/s superficial, toward -y) and the
# same outlet 4 mm under the surface at 0 Pa gauge, through a medium of porosity 0.5 and the
# permeability that injection_flow_2d's matrix measured in its periodic cell (darcy_matrix_2d at
# 10 um: K = 7.98e-11 m^2). The pores are not resolved, so the spacing is set by the column, not
# the grains: 40 um, 1700 particles, 6 s on 2 cores. What it is for: microneedle_injection_continuum_2d
# rides it and is compared with the resolved injection, to test the continuum model that the 3D
# injection (injection_continuum_flow_3d.yaml) uses.
# Density diffusion is off: its mass flux down the Darcy pressure gradient left the flow 2.2 % short
# at this spacing (`hemosph check` prints the estimate); the Darcy drag damps the acoustic noise it
# is there for (the pressure is linear to 3e-5 Pa rms without it).
name: injection_continuum_flow_2d
dimension: 2
domain:
  min: [-0.4 mm, 0 mm]
  max: [0.4 mm, 3.4 mm]
  periodic: [x]
porous_medium:
  permeability: 7.98e-11 m^2   # darcy_matrix_2d (the resolved dermis of injection_flow_2d)
  porosity: 0.5                # Table 3-1; the drug moves in the pores at the Darcy velocity over it
particles:
  spacing: 40 um
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 999 kg/m^3          # the drug solution, Table 3-1
  kinematic_viscosity: 1.001e-6 m^2/s
  sound_speed: 4 m/s           # the pressure settles over 3.7 ms (`hemosph check`)
open_boundaries:
  axis: y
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
  end: 30 ms                   # 8 settling times: the flow within 0.05 % of its steady state
output:
  interval: 5 ms
