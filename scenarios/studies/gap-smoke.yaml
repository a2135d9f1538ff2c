# A fast gap study on the 10 s smoke scenario (checks the sweep machinery end to end).
scenario: smoke
methods: all
seeds: [1]
curve_axis: gap_length
axes:
  - {name: gap_length, flag: --gap-length, values: [0, 4, 8, 12, 16]}
fixed:
  detector.random_miss_rate: 0.0
  --gap-start: 20
