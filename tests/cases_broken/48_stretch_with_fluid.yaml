# expect: has no fluid: remove `fluid`
dimension: 3
stretch:
  forces: ../../cases/validation/reference/rbc_stretch_exp_setA_hemocell.csv
fluid:
  density: 1000 kg/m^3
