# Drug particles random-walking in free space (fluid/brownian_drug.hpp) against the exact solution:
# a slab of particles released between reflecting walls, the fraction below a plane after t
# against the erfc solution summed over the walls' images (Carslaw & Jaeger 1959). D is the
# dissertation's (Table 3-1). The tolerance of each row is 4 binomial standard deviations of a
# fraction of count x trials independent particles (printed per row).
name: drug_walk_erfc_2d
dimension: 2
domain:
  min: [0 mm, 0 mm]
  max: [1 mm, 2 mm]
  periodic: [x]
drug_particles:
  count: 20000
  diffusivity: 1.38e-8 m^2/s
  region:
    min: [0 mm, 1.2 mm]
    max: [1 mm, 1.6 mm]
  depth_plane: 1.0 mm
time:
  end: 20 s                   # sqrt(D t) = 0.53 mm: the cloud has met the top wall
output:
  interval: 4 s
validation:
  type: drug_walk_erfc
  quick:
    drug_particles.count: 5000
