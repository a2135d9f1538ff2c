"""Pieces of scripts/report.py: shared helpers, the run page, the KITTI/eval page, the sweep page."""
