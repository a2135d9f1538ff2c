# `slammot fidelity` end to end: exports a short scenario, runs scripts/fidelity on it and a few
# shared KITTI sequences (skips without them), and the transfer tau on small results files.
slammot_add_test(NAME test_fidelity
  SOURCES fidelity_test.cpp
  LIBS slammot_driver
  LABELS integration)

# Issue 20 item 4: every pointrcnn row passes on short runs of the suite and VRU scenarios
# (the pedestrian rows still failing are listed in the test); skips without the shared data.
slammot_add_test(NAME test_fidelity_pointrcnn
  SOURCES pointrcnn_rows_test.cpp
  LIBS slammot_driver
  LABELS integration)
