# `slammot fidelity` end to end: exports a short scenario, runs scripts/fidelity on it and a few
# shared KITTI sequences (skips without them), and the transfer tau on small results files.
slammot_add_test(NAME test_fidelity
  SOURCES fidelity_test.cpp
  LIBS slammot_driver
  LABELS integration)
