# Poiseuille flow through an open pipe (Hagen-Poiseuille): water at rest in a tube of radius
# R = 0.5 mm walled by fixed boundary particles, fed from t = 0 through an inlet buffer at x = 0 with
# the developed profile u = 2 U (1 - (r/R)^2) of mean speed U and drained through an outlet buffer at
# x = L held at zero gauge pressure (Tafuni et al. 2018 buffers; docs/open_boundaries.md). No body
# force: the pressure drop drives the flow. Checks, at steady state, the velocity profile in the middle
# third against the paraboloid, the pressure gradient against -8 mu U / R^2, the outlet pressure and
# the mass balance: the pipe counterpart of poiseuille_open_2d.
name: poiseuille_open_pipe_3d
dimension: 3
vessel:
  shape: tube
  radius: 0.5 mm            # R
  length: 2 mm              # 4 R
particles:
  spacing: 41.6667 um       # R/12
  smoothing_ratio: 1.0
  kernel: quintic
fluid:
  density: 1000 kg/m^3
  kinematic_viscosity: 1.0e-6 m^2/s
open_boundaries:
  axis: x
  inlet:
    profile: parabolic
    mean_speed: 1 mm/s        # Re = U 2R / nu = 1
  outlet:
    pressure: 0 Pa
methods:
  viscosity: morris_1997
time:
  end: 0.8 s                # 3.2 viscous times R^2/nu; the slowest mode (e-folding R^2/(5.78 nu) = 43 ms) gone
output:
  interval: 0.1 s
validation:
  type: open_channel_poiseuille
  tolerance: 0.01            # RMS profile error over the peak speed: the periodic steady rows' 1 %
  pressure_tolerance: 0.05   # pressure gradient (relative) and outlet pressure (over the drop)
  quick:
    particles.spacing: 50 um   # R/10, as the periodic pipe row's quick variant
