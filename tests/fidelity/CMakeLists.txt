# `slammot fidelity` end to end: exports a short scenario, runs scripts/fidelity on it and a few
# shared KITTI sequences (skips without them), and the transfer tau on small results files.
slammot_add_test(NAME test_fidelity
  SOURCES fidelity_test.cpp
  LIBS slammot_driver
  LABELS integration)

# Issue 20 item 4: every judged pointrcnn row passes on short runs of two suite scenarios (cars)
# and on the whole VRU scenarios (pedestrians, cyclists); skips without the shared data.
slammot_add_test(NAME test_fidelity_pointrcnn
  SOURCES pointrcnn_rows_test.cpp
  LIBS slammot_driver
  LABELS integration)
