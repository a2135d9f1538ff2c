"""Detector fidelity (issue 20, items 4 and 5): the same statistics on the emulator's export and on
real KITTI detections, with bootstrap tolerances (docs/fidelity.md), and the tracker-ranking
transfer check. Entry point: cli.py, run by `slammot fidelity`."""
