# The detection-covariance scale beta (Sigma_j = Gamma (1 - c_det) beta, paper Eq. 5) on tracking
# isolated from odometry (ground-truth ego poses): MOTA, HOTA and ID switches of conf against beta.
# conf-pred (Sigma_j = Gamma, beta unused) is the control: its rows must not move with beta.
#   build/bin/slammot sweep scenarios/studies/beta.yaml --jobs 2
#   build/bin/slammot sweep --merge runs/sweep-beta-<time>
scenario: intersection-occlusion
methods: [conf, conf-pred]
seeds: [1]
axes:
  - {name: beta, set: tracker.beta, values: [5, 10, 20, 40, 80]}
fixed:
  --gt-ego: true
