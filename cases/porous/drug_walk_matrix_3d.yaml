# Diffusion of drug particles through a random matrix of overlapping spheres at porosity 0.5 (the
# dermis of the dissertation's Table 3-1): the effective diffusivity D_e = porosity x D_pore, from
# the long-time slope of the particles' mean squared displacement, must stay below the
# Hashin-Shtrikman (1962) upper bound for any isotropic medium of that porosity (Maxwell's
# 2 (1 - f) / (2 + f) for insulating spheres at solid fraction f). The tortuosity factor D / D_pore is
# reported: it is what slows the microneedle's drug in the matrix relative to free diffusion.
# After 2 s the particles have travelled ~10 grain radii (the pore-scale time R^2 / D is 45 ms).
name: drug_walk_matrix_3d
dimension: 3
domain:
  min: [0 mm, 0 mm, 0 mm]
  max: [1 mm, 1 mm, 4 mm]
  periodic: [x, y]
drug_particles:
  count: 10000
  diffusivity: 1.38e-8 m^2/s
  region:                     # a band 1.5 mm from both walls: 6 rms displacements
    min: [0 mm, 0 mm, 1.5 mm]
    max: [1 mm, 1 mm, 2.5 mm]
  depth_plane: 1.5 mm
  matrix:
    porosity: 0.5
    grain_radius: 25 um
    seed: 1
  trials: 2
time:
  end: 2 s
output:
  interval: 0.5 s
validation:
  type: drug_walk_matrix
  quick:
    drug_particles.count: 4000
    time.end: 1 s               # 22 pore-scale times
