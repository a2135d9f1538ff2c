# The gap-length study with tracking isolated from odometry (ground-truth ego poses): ID recovery
# and ID switches against the forced gap length k for every method (issue 6's measurement).
#   build/bin/slammot sweep scenarios/studies/gap-length-gt-ego.yaml --jobs 2
scenario: intersection-occlusion
methods: all
seeds: [1]
curve_axis: gap_length
axes:
  - {name: gap_length, flag: --gap-length, values: {from: 0, to: 20}}
fixed:
  detector.random_miss_rate: 0.0
  --gt-ego: true
