# Missed-detection stress study (issue 10, item 4): ID recovery and ID switches against the length
# k of forced detection gaps, for every method. Each run forces k consecutive missed frames on
# every object, every k + 40 frames from frame 30, on top of natural occlusion; random misses are
# off so the forced gaps dominate. One `slammot run` process per job.
#   build/bin/slammot sweep scenarios/studies/gap-length.yaml --jobs 2
#   build/bin/slammot sweep scenarios/studies/gap-length.yaml --emit-jobs jobs.txt   # parallel/Slurm
#   build/bin/slammot sweep --merge runs/sweep-gap-length-<time>
scenario: intersection-occlusion
methods: all
seeds: [1]
curve_axis: gap_length
axes:
  - {name: gap_length, flag: --gap-length, values: {from: 0, to: 20}}
fixed:
  detector.random_miss_rate: 0.0
