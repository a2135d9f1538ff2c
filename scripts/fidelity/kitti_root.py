"""Readers of a KITTI tracking root: label_02, AB3DMOT detections, poses, calib, seqmap, scans.
Both sides (the real data and the emulator's export) go through these same functions."""

import pathlib

import numpy as np

# class -> (AB3DMOT type code, label types a box of the class counts as true for (FP rule of
# scripts/kitti-detector-stats), the label type recall is measured on, BEV match radius m)
CLASSES = {
    "Car": (2, {"Car", "Van", "Truck"}, "Car", 2.0),
    "Pedestrian": (1, {"Pedestrian", "Person_sitting"}, "Pedestrian", 1.0),
    "Cyclist": (3, {"Cyclist"}, "Cyclist", 1.0),
}


class InputError(Exception):
    pass


def read_seqmap(path):
    """[(sequence, first frame, frame count or last index)]: both seqmap spellings give a bound."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise InputError(f"seqmap {path} not found")
    seqs = []
    for n, line in enumerate(path.read_text().splitlines(), 1):
        f = line.split()
        if not f:
            continue
        if len(f) != 4:
            raise InputError(f"{path}:{n}: expected 'seq empty first last', got '{line}'")
        seqs.append((f[0], int(f[2]), int(f[3])))
    if not seqs:
        raise InputError(f"{path}: no sequences")
    return seqs


def read_labels(path):
    """frame -> list of dicts (type, track, truncated, occluded, h w l, x y z, ry)."""
    out = {}
    for n, line in enumerate(pathlib.Path(path).read_text().splitlines(), 1):
        f = line.split()
        if not f:
            continue
        if len(f) < 17:
            raise InputError(f"{path}:{n}: expected 17 columns, got {len(f)}")
        if f[2] == "DontCare":
            continue
        try:
            v = [float(x) for x in f[3:17]]
            row = {"type": f[2], "track": int(f[1]), "truncated": v[0], "occluded": int(v[1]),
                   "hwl": np.array(v[7:10]), "xyz": np.array(v[10:13]), "ry": v[13]}
        except ValueError as e:
            raise InputError(f"{path}:{n}: {e}") from None
        out.setdefault(int(f[0]), []).append(row)
    return out


def read_detections(path, code):
    """frame -> array (k, 8): score, h, w, l, x, y, z, ry of the class code."""
    out = {}
    for n, line in enumerate(pathlib.Path(path).read_text().splitlines(), 1):
        f = line.strip().split(",")
        if f == [""]:
            continue
        if len(f) != 15:
            raise InputError(f"{path}:{n}: expected 15 comma-separated columns, got {len(f)}")
        try:
            if int(f[1]) == code:
                out.setdefault(int(f[0]), []).append([float(x) for x in f[6:14]])
        except ValueError as e:
            raise InputError(f"{path}:{n}: {e}") from None
    return {k: np.array(v) for k, v in out.items()}


def read_poses(path):
    rows = [list(map(float, l.split())) for l in pathlib.Path(path).read_text().splitlines() if l.strip()]
    for n, r in enumerate(rows, 1):
        if len(r) != 12:
            raise InputError(f"{path}:{n}: expected 12 numbers (3x4 pose), got {len(r)}")
    return [np.array(r).reshape(3, 4) for r in rows]


def read_calib_velo_to_rect(path):
    """4x4 rectified-camera-from-velodyne transform; both calib spellings (R0_rect: / R_rect,
    Tr_velo_to_cam: / Tr_velo_cam)."""
    mats = {}
    for line in pathlib.Path(path).read_text().splitlines():
        f = line.split()
        if f:
            mats[f[0].rstrip(":")] = f[1:]
    r = mats.get("R0_rect", mats.get("R_rect"))
    t = mats.get("Tr_velo_to_cam", mats.get("Tr_velo_cam"))
    if r is None or len(r) != 9 or t is None or len(t) != 12:
        raise InputError(f"{path}: needs R0_rect/R_rect (9 numbers) and Tr_velo_to_cam/Tr_velo_cam (12)")
    R, T = np.eye(4), np.eye(4)
    R[:3, :3] = np.array(r, dtype=float).reshape(3, 3)
    T[:3, :4] = np.array(t, dtype=float).reshape(3, 4)
    return R @ T


def read_scan(path):
    pts = np.fromfile(path, dtype="<f4")
    if pts.size % 4:
        raise InputError(f"{path}: size is not a multiple of 16 bytes")
    return pts.reshape(-1, 4)[:, :3].astype(float)
