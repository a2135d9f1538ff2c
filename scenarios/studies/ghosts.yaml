# Persistent false positives (issue 20): parked-street with the PointRCNN profile, the phantom
# component off and on, and the i.i.d. clutter at every false positive in view (2.54) or cut to
# the 1.38 singletons a frame that remain once chains of two or more frames are phantoms (both in
# the camera view, drawn x 360 / 80 per sweep; train-minus-val). (true, 1.38) is the profile's
# own mix, the KITTI-matched one.
#   build/bin/slammot sweep scenarios/studies/ghosts.yaml --jobs 2
#   build/bin/slammot sweep --merge runs/sweep-ghosts-<time>
scenario: parked-street
methods: all
seeds: [1]
frames: 150
axes:
  - {name: ghosts, set: detector.persistent_false_positives.enabled, values: [false, true]}
  - {name: iid_fp_rate, set: detector.fp_rate_per_frame, values: [2.54, 1.38]}
fixed:
  detector.profile: pointrcnn
