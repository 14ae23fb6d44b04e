# expect: cell.shear_modulus
dimension: 3
cell:
  shear_modulus: 6 uN
stretch:
  forces: ../../cases/validation/reference/rbc_stretch_exp_setA_hemocell.csv
