"""Per-class record tables of one side (real or emulated): one row per ground-truth object, per
detection, per matched pair, per frame, per false-positive chain and per lag-1 error pair, each
tagged with its bootstrap unit. Every statistic of rows.py is a function of these tables, so both
sides are measured by the same code."""

import importlib.machinery
import importlib.util
import math
import pathlib

import numpy as np

from fidelity import geometry as geo
from fidelity import ghosts as gh
from fidelity import kitti_root as kr

_STATS = pathlib.Path(__file__).resolve().parent.parent / "kitti-detector-stats"
_loader = importlib.machinery.SourceFileLoader("kitti_detector_stats", str(_STATS))
_spec = importlib.util.spec_from_loader("kitti_detector_stats", _loader)
detector_stats = importlib.util.module_from_spec(_spec)
_loader.exec_module(detector_stats)  # link_chains: the chain rule of docs/detector-false-positives.md

LINK_M = 1.0          # next-frame link radius of false positives (kitti-detector-stats default)
BLOCK_FRAMES = 50     # bootstrap block when a side has too few sequences to resample them
MIN_SEQUENCE_UNITS = 8


class Side:
    """root: KITTI root (label_02, calib, velodyne); detections: <Class>/<seq>.txt; poses: folder of
    camera poses; seqs: [(seq, first, bound)]; points_seqs: further sequences whose scan frames
    feed only the points rows."""

    def __init__(self, name, root, detections, poses, seqs, points_seqs=()):
        self.name, self.root, self.detections, self.poses = name, pathlib.Path(root), pathlib.Path(detections), pathlib.Path(poses)
        self.seqs, self.points_seqs = list(seqs), list(points_seqs)
        self.by_sequence = len(self.seqs) >= MIN_SEQUENCE_UNITS

    def unit(self, seq, frame):
        return seq if self.by_sequence else f"{seq}/{frame // BLOCK_FRAMES}"

    def scan(self, seq, frame):
        p = self.root / "velodyne" / seq / f"{frame:06d}.bin"
        return p if p.is_file() else None


def _match(gts, dets, radius):
    """One-to-one, nearest first, BEV centre distance <= radius: [(gt index, det index)]."""
    if not gts or not len(dets):
        return []
    g = np.array([[o["xyz"][0], o["xyz"][2]] for o in gts])
    d = np.hypot(g[:, None, 0] - dets[None, :, 4], g[:, None, 1] - dets[None, :, 6])
    pairs, tg, td = [], set(), set()
    for flat in np.argsort(d, axis=None, kind="stable"):
        i, j = divmod(int(flat), d.shape[1])
        if d[i, j] > radius:
            break
        if i not in tg and j not in td:
            tg.add(i), td.add(j), pairs.append((i, j))
    return pairs


# The columns of every table, so that an empty table (a class nothing was simulated of) still has them.
SCHEMA = {
    "gt": ("unit", "hit", "range", "occluded", "points", "points_only"),
    "det": ("unit", "score", "tp", "fp"),
    "pair": ("unit", "score", "iou", "range", "along", "across", "dh", "dw", "dl", "yaw", "flip"),
    "frame": ("unit", "fp"),
    "fp": ("unit", "recur"),
    "fp_range": ("unit", "range"),
    "chain": ("unit", "length"),
    # ghost tracks of >= 2 boxes (fidelity/ghosts.py) and their mean raw score
    "ghost": ("unit", "span", "hits", "score"),
    "ghost_link": ("unit", "gap"),
    # per frame: single-box ghosts, ghosts of >= 2 boxes born, long ones born and their boxes
    "ghost_frame": ("unit", "singles", "births", "long_births", "long_boxes"),
    "lag": ("unit", "along0", "along1", "across0", "across1", "yaw0", "yaw1"),
}


class Tables:
    def __init__(self):
        self.rows = {k: [] for k in SCHEMA}

    def add(self, table, **row):
        self.rows[table].append(row)

    def arrays(self):
        out = {}
        for k, rows in self.rows.items():
            out[k] = {c: np.array([r[c] for r in rows]) for c in SCHEMA[k]}
        return out


def _sequence(side, cls, seq, first, bound, t, points_only):
    code, fp_types, gt_type, radius = kr.CLASSES[cls]
    label_path, det_path = side.root / "label_02" / f"{seq}.txt", side.detections / cls / f"{seq}.txt"
    for p in (label_path, det_path):
        if not p.is_file():
            raise kr.InputError(f"{side.name}: missing {p}")
    labels, dets = kr.read_labels(label_path), kr.read_detections(det_path, code)
    poses = kr.read_poses(side.poses / f"{seq}.txt")
    velo_to_rect = None
    frames = range(first, min(bound + 1, len(poses)))
    fp_world, errors = ([], []), {}  # per frame: world BEV positions (k, 2), raw scores (k,)
    for fr in frames:
        scan = side.scan(seq, fr)
        if points_only and scan is None:
            continue
        pts = None
        gt_type = kr.CLASSES[cls][2]
        wanted = any(o["type"] == gt_type and geo.in_fov(o["xyz"][0], o["xyz"][2]) for o in labels.get(fr, []))
        if points_only and not wanted:
            continue
        if scan is not None and wanted:  # a scan only matters where it has boxes to count in
            if velo_to_rect is None:
                velo_to_rect = kr.read_calib_velo_to_rect(side.root / "calib" / f"{seq}.txt")
            raw = kr.read_scan(scan)
            pts = raw @ velo_to_rect[:3, :3].T + velo_to_rect[:3, 3]
        _frame(side, cls, seq, fr, labels.get(fr, []), dets.get(fr, np.zeros((0, 8))), poses[fr], pts,
               t, points_only, fp_world, errors)
    if points_only:
        return
    _chains(side, seq, list(frames), fp_world, t)
    _lags(side, seq, errors, t)


def _frame(side, cls, seq, fr, labels, dets, pose, pts, t, points_only, fp_world, errors):
    code, fp_types, gt_type, radius = kr.CLASSES[cls]
    unit = side.unit(seq, fr)
    if len(dets):
        dets = dets[geo.in_fov(dets[:, 4], dets[:, 6])]
    gts = [o for o in labels if o["type"] == gt_type and geo.in_fov(o["xyz"][0], o["xyz"][2])]
    pairs = _match(gts, dets, radius)
    hit = {i for i, _ in pairs}
    for i, o in enumerate(gts):
        n = geo.points_in_box(pts, o["hwl"], o["xyz"], o["ry"]) if pts is not None else -1
        t.add("gt", unit=unit, hit=float(i in hit), range=math.hypot(o["xyz"][0], o["xyz"][2]),
              occluded=o["occluded"], points=n, points_only=points_only)
    if points_only:
        return
    near = np.array([[o["xyz"][0], o["xyz"][2]] for o in labels if o["type"] in fp_types]).reshape(-1, 2)
    matched = {j: i for i, j in pairs}
    world = []
    for j, d in enumerate(dets):
        fp = not len(near) or np.hypot(near[:, 0] - d[4], near[:, 1] - d[6]).min() > radius
        t.add("det", unit=unit, score=d[0], tp=float(j in matched), fp=float(fp))
        if fp:
            t.add("fp_range", unit=unit, range=math.hypot(d[4], d[6]))
            pw = pose[:, :3] @ d[4:7] + pose[:, 3]
            world.append((pw[0], pw[2], d[0]))
    world = np.array(world).reshape(-1, 3)
    fp_world[0].append(world[:, :2])
    fp_world[1].append(world[:, 2])
    t.add("frame", unit=unit, fp=float(len(world)))
    for i, j in pairs:
        o, d = gts[i], dets[j]
        g = np.concatenate([o["hwl"], o["xyz"], [o["ry"]]])
        along, across = geo.ray_errors(o["xyz"][0], o["xyz"][2], d[4], d[6])
        dyaw = geo.wrap(d[7] - o["ry"])
        flip = abs(dyaw) > math.pi / 2
        small_yaw = geo.wrap(dyaw - math.pi) if flip else dyaw
        t.add("pair", unit=unit, score=d[0], iou=geo.iou3d(d[1:8], g), range=math.hypot(o["xyz"][0], o["xyz"][2]),
              along=along, across=across, dh=d[1] - g[0], dw=d[2] - g[1], dl=d[3] - g[2],
              yaw=small_yaw, flip=float(flip))
        errors[(o["track"], fr)] = (unit, along, across, small_yaw)


def _chains(side, seq, frames, fp, t):
    fp_world, fp_score = fp
    for k, pts in enumerate(fp_world[:-1]):
        nxt = fp_world[k + 1]
        for p in pts:
            recur = len(nxt) and np.hypot(nxt[:, 0] - p[0], nxt[:, 1] - p[1]).min() <= LINK_M
            t.add("fp", unit=side.unit(seq, frames[k]), recur=float(bool(recur)))
    chains, _, _ = detector_stats.link_chains(fp_world, LINK_M)
    for c in chains:
        t.add("chain", unit=side.unit(seq, frames[c[0][0]]), length=float(len(c)))
    ghosts = gh.link_ghosts(fp_world, LINK_M)
    singles, births, long_births, long_boxes = (np.zeros(len(frames)) for _ in range(4))
    for g in ghosts:
        (singles if len(g) == 1 else births)[g[0][0]] += 1
        if len(g) >= gh.LONG_BOXES:
            long_births[g[0][0]] += 1
            long_boxes[g[0][0]] += len(g)
    for k in range(len(frames)):
        t.add("ghost_frame", unit=side.unit(seq, frames[k]), singles=singles[k], births=births[k],
              long_births=long_births[k], long_boxes=long_boxes[k])
    for g in ghosts:
        if len(g) < 2:
            continue
        unit = side.unit(seq, frames[g[0][0]])
        score = float(np.mean([fp_score[k][j] for k, j in g]))
        t.add("ghost", unit=unit, span=float(gh.span(g)), hits=float(len(g)), score=score)
        for gap in gh.gaps(g):
            t.add("ghost_link", unit=unit, gap=float(gap))


def _lags(side, seq, errors, t):
    for (track, fr), (unit, along, across, yaw) in errors.items():
        nxt = errors.get((track, fr + 1))
        if nxt is not None:
            t.add("lag", unit=unit, along0=along, along1=nxt[1], across0=across, across1=nxt[2],
                  yaw0=yaw, yaw1=nxt[3])


def build(side, cls):
    """The record tables of one class on one side (numpy column arrays per table)."""
    t = Tables()
    for seq, first, bound in side.seqs:
        _sequence(side, cls, seq, first, bound, t, False)
    for seq, first, bound in side.points_seqs:
        _sequence(side, cls, seq, first, bound, t, True)
    return t.arrays()
