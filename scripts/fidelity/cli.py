#!/usr/bin/python3
"""Statistics side of `slammot fidelity` (docs/fidelity.md); the C++ command exports the
scenarios and calls this. Also usable alone:

  cli.py stats --real-root K --real-detections D --real-poses P --real-seqmap S --emulator-root E
               --profile NAME [--real-detector pointrcnn] [--classes Car,Pedestrian,Cyclist] --out DIR
  cli.py transfer --suite RUN1 [RUN2 ...] --kitti KRUN --out DIR
Writes DIR/fidelity.json (or transfer.json), the markdown table next to it, and DIR/report.html.
Exit 0 done (verdicts are data, not errors), 1 bad input."""

import argparse
import json
import pathlib
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent))

from fidelity import compare, kitti_root, records, report, transfer  # noqa: E402

SCHEMA_VERSION = 1


def _real_side(a):
    root = pathlib.Path(a.real_root)
    seqs = kitti_root.read_seqmap(a.real_seqmap)
    listed = {s for s, _, _ in seqs}
    velo = root / "velodyne"
    # Points rows need scans; the real root has them for a few sequences, possibly outside the seqmap.
    extra = sorted(p.name for p in velo.iterdir() if p.is_dir() and p.name not in listed) if velo.is_dir() else []
    points = [(s, 0, 10 ** 6) for s in extra if (root / "label_02" / f"{s}.txt").is_file()]
    return records.Side("real", root, a.real_detections, a.real_poses, seqs, points)


def _scan_frames(side):
    out = {}
    for seq, first, bound in side.seqs + side.points_seqs:
        d = side.root / "velodyne" / seq
        n = len(list(d.glob("*.bin"))) if d.is_dir() else 0
        if n:
            out[seq] = n
    return out


def stats(a):
    real = _real_side(a)
    e = pathlib.Path(a.emulator_root)
    emu = records.Side("emulator", e, e / "detections", e / "poses", kitti_root.read_seqmap(e / "evaluate_tracking.seqmap"))
    measured = a.profile == a.real_detector
    classes = [c for c in a.classes.split(",") if c]
    for c in classes:
        if c not in kitti_root.CLASSES:
            raise kitti_root.InputError(f"--classes: unknown class '{c}' (valid: {', '.join(kitti_root.CLASSES)})")
    results = [compare.compare_class(real, emu, c, measured) for c in classes]
    doc = {"schema_version": SCHEMA_VERSION, "command": "fidelity", "profile": a.profile,
           "real_detector": a.real_detector, "basis": "measured" if measured else "assumption",
           "real": {"root": str(real.root), "detections": str(real.detections), "seqmap": a.real_seqmap,
                    "sequences": [s for s, _, _ in real.seqs],
                    "points_rows_from": _scan_frames(real)},
           "emulator": {"root": str(emu.root), "sequences": [s for s, _, _ in emu.seqs],
                        "scenarios": a.scenario or [], "points_rows_from": _scan_frames(emu)},
           "classes": results,
           "pass": all(r["pass"] for r in results if r["status"] == "ok") and any(r["status"] == "ok" for r in results)}
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "fidelity.json").write_text(json.dumps(doc, indent=2, allow_nan=False) + "\n")
    text = _stats_text(doc)
    (out / "fidelity.md").write_text(text)
    report.write(out)
    print(text, end="")


def _stats_text(doc):
    pts_r = ", ".join(f"{s}: {n} scans" for s, n in doc["real"]["points_rows_from"].items()) or "none"
    head = [f"Detector fidelity: profile {doc['profile']} against {doc['real_detector']} "
            f"({doc['real']['detections']}), basis: {doc['basis']}",
            f"real: {len(doc['real']['sequences'])} sequences ({doc['real']['seqmap']}); points rows only from "
            f"frames with scans ({pts_r})",
            f"emulator: {', '.join(doc['emulator']['scenarios']) or doc['emulator']['root']}", ""]
    if doc["basis"] == "assumption":
        head.insert(1, f"profile {doc['profile']} is not fitted to {doc['real_detector']}: every row is an "
                       "assumption (verdicts say how far it is from this detector)")
    body = "\n".join(compare.table_text(r) for r in doc["classes"])
    return "\n".join(head) + "\n" + body + f"\nOverall: {'PASS' if doc['pass'] else 'FAIL'}\n"


def run_transfer(a):
    doc = transfer.transfer(a.suite, a.kitti)
    doc = {"schema_version": SCHEMA_VERSION, "command": "fidelity --transfer", **doc}
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "transfer.json").write_text(json.dumps(doc, indent=2, allow_nan=False) + "\n")
    text = transfer.table_text(doc)
    (out / "transfer.md").write_text(text)
    report.write(out)
    print(text, end="")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    sub = ap.add_subparsers(dest="mode", required=True)
    s = sub.add_parser("stats")
    for k in ("real-root", "real-detections", "real-poses", "real-seqmap", "emulator-root", "profile", "out"):
        s.add_argument("--" + k, required=True)
    s.add_argument("--real-detector", default="pointrcnn")
    s.add_argument("--classes", default="Car,Pedestrian,Cyclist")
    s.add_argument("--scenario", action="append")
    t = sub.add_parser("transfer")
    t.add_argument("--suite", nargs="+", required=True)
    t.add_argument("--kitti", required=True)
    t.add_argument("--out", required=True)
    a = ap.parse_args()
    try:
        stats(a) if a.mode == "stats" else run_transfer(a)
    except kitti_root.InputError as e:
        print(f"fidelity: error: {e}", file=sys.stderr)
        sys.exit(1)


if __name__ == "__main__":
    main()
