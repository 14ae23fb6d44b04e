# expect: file not found
dimension: 3
stretch:
  forces: no_such_forces.csv
