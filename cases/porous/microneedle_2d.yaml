# The dissertation's 2D microneedle (3.5.2, Table 3-1): 1200 drug particles leave a needle 600 um
# long with a 400 um base, pierced into skin 4 mm deep (the dermis and what lies below), and
# random-walk through a fixed matrix of overlapping grains at porosity 0.5; the particles below the
# dermis-fat interface (2 mm under the surface) are counted over 30 s, in 3 trials with different
# matrices. The interstitial flow is not solved: at 0.1-2 um/s its Peclet number over the 1.4 mm
# from the tip to the plane is U L / D < 0.2 (docs/porous.md), so the drug diffuses.
# The study's 0.0005 N per particle: `--set drug_particles.force_per_particle=0.0005N` (docs).
name: microneedle_2d
dimension: 2
domain:
  min: [-2.5 mm, 0 mm]
  max: [2.5 mm, 4 mm]         # the skin surface at y = 4 mm
drug_particles:
  count: 1200
  diffusivity: 1.38e-8 m^2/s  # Table 3-1
  needle:
    tip: [0 mm, 3.4 mm]
    length: 600 um
    base_diameter: 400 um
  depth_plane: 2 mm           # 2 mm under the surface: the dermis-fat interface
  dose: 1.072e-9 mol          # 42.67 mol/m^3 in the needle's 2.51e-11 m^3 (3.5.2)
  effective_concentration: 0.004267 mol/m^3
  thickness: 0.98175 mm       # the 2D domain then has the 3D cylinder's volume, 1.963e-8 m^3 (3.5.2)
  matrix:
    porosity: 0.5
    grain_radius: 50 um
    seed: 1
  trials: 3
time:
  end: 30 s
output:
  interval: 5 s
  probe_interval: 0.5 s
validation:
  type: microneedle
  reference: microneedle_study.csv
  quick:
    drug_particles.count: 400
    drug_particles.trials: 2
