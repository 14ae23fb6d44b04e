# expect: expected a map of keys at the top level
- dimension: 2
- time: 1 s
