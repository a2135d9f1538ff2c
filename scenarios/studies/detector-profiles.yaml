# Detector profile x random-miss rate (Markov on/off misses, docs/simulation.md) for every method,
# three seeds each, no forced gaps: how the methods degrade as the detector gets worse.
scenario: intersection-occlusion
methods: all
seeds: {from: 1, to: 3}
axes:
  - {name: profile, set: detector.profile, values: [pvrcnn, pointrcnn, second]}
  - {name: miss_rate, set: detector.random_miss_rate, values: [0.0, 0.02, 0.05, 0.1]}
