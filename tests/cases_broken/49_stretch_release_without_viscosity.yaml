# expect: the recovery needs cell.membrane_viscosity > 0
dimension: 3
cell:
  vertices: 252
stretch:
  forces: ../../cases/validation/reference/rbc_stretch_exp_setA_hemocell.csv
  release: true
