# The gap-length study with three seeds per k (means and spread over seeds in the merged curve).
scenario: intersection-occlusion
methods: all
seeds: {from: 1, to: 3}
curve_axis: gap_length
axes:
  - {name: gap_length, flag: --gap-length, values: {from: 0, to: 20, step: 2}}
fixed:
  detector.random_miss_rate: 0.0
