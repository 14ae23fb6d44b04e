# Optical-tweezers stretching of one healthy red blood cell (Mills et al. 2004, Mol. Cell. Biomech.
# 1:169): silica beads at opposite ends of the rim pull with equal and opposite forces 0-193 pN;
# the equilibrium axial and transverse diameters at each force level of the measured data set are
# compared with both digitisations of the experiment (pass: inside the union of their error bars).
# No fluid: the stretch is quasi-static, solved by dynamic relaxation of the Bullet soft body.
# The release at the end follows the shape recovery with the membrane viscosity on.
name: rbc_stretch
dimension: 3
cell:
  vertices: 500
  shear_modulus: 5.5 uN/m        # physical (5-10 uN/m); the calibration in docs/cells.md
  bending_modulus: 2e-19 J
  area_modulus_global: 5 mN/m
  area_modulus_local: 0.1 mN/m
  volume_modulus: 5 kPa
  membrane_viscosity: 1e-6 N*s/m # used in the release only (Hochmuth 1979: 0.6-1e-6 N s/m)
  mass: 100 pg
stretch:
  forces: ../validation/reference/rbc_stretch_exp_setA_hemocell.csv
  contact_diameter: 2 um
  release: true
  release_time: 0.6 s
output:
  interval: 1 s
validation:
  type: rbc_stretch
  reference: ../validation/reference/rbc_stretch_exp_setA_hemocell.csv
  reference_b: ../validation/reference/rbc_stretch_exp_setB_korali_mills2004.csv
  quick:
    cell.vertices: 252
    stretch.release_time: 0.3 s
