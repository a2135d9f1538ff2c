#!/usr/bin/python3
"""report.html of a `slammot run`, `kitti` or `eval` folder, or sweep_report.html of a sweep.

    report.py RUN_DIR            reads results.json, run_config.json and the run's CSV tables
    report.py --kitti DIR        reads a `slammot kitti` folder's results.json
    report.py --eval DIR         reads a `slammot eval --out DIR` folder's eval.json
    report.py --sweep SWEEP_DIR  reads sweep_curve.csv (written by `slammot sweep --merge`)

Plots are made with matplotlib. Without matplotlib the HTML is still written, with the tables and
a warning instead of the plots. Every file is written to a temporary name and renamed, so an
existing report stays whole if this script fails. The commands run this script themselves
(driver/src/report/report.cpp); scripts/screenshot-report renders a page to a PNG.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from report_lib.kitti_page import eval_report, kitti_report  # noqa: E402
from report_lib.run_page import run_report  # noqa: E402
from report_lib.sweep_page import sweep_report  # noqa: E402

MODES = {"--sweep": sweep_report, "--kitti": kitti_report, "--eval": eval_report}


def main(argv):
    if len(argv) == 3 and argv[1] in MODES:
        MODES[argv[1]](argv[2])
    elif len(argv) == 2 and not argv[1].startswith("-"):
        run_report(argv[1])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
