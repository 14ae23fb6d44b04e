# The dissertation's 3D microneedle (3.6): about 8000 drug particles leave a cone 600 um long with a
# 400 um base into a cylinder of skin 4 mm high and 2.5 mm in radius, and
# random-walk through a fixed matrix of overlapping spheres at porosity 0.5 whose radius, 148 um,
# puts about 4000 grains in the cylinder, the study's count of matrix points (the study's volume,
# 1.963e-8 m^3, is that of a 1.25 mm radius: with its 2.5 mm it is 7.85e-8 m^3); the particles past
# the dermis-fat interface (2 mm under the surface) are counted over 120 s, in 3 trials. As in 2D the
# interstitial flow is not solved (Peclet number < 0.2, docs/porous.md).
name: microneedle_3d
dimension: 3
domain:
  min: [-2.5 mm, -2.5 mm, 0 mm]
  max: [2.5 mm, 2.5 mm, 4 mm]   # the skin surface at z = 4 mm
drug_particles:
  count: 8000
  diffusivity: 1.38e-8 m^2/s
  cylinder_radius: 2.5 mm
  needle:
    tip: [0 mm, 0 mm, 3.4 mm]
    length: 600 um
    base_diameter: 400 um
  depth_plane: 2 mm
  dose: 1.072e-9 mol
  effective_concentration: 0.004267 mol/m^3
  matrix:
    porosity: 0.5
    grain_radius: 148 um
    seed: 1
  trials: 3
time:
  end: 120 s
output:
  interval: 20 s
  probe_interval: 1 s
validation:
  type: microneedle
  reference: microneedle_study.csv
  quick:
    drug_particles.count: 500
    drug_particles.trials: 2
    time.end: 60 s
