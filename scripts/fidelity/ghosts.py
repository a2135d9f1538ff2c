"""Ghost tracks: a detector's false positives linked over short gaps.

A real detector's ghost on a wall or a parked row does not fire every frame: it flickers. Linking
unmatched boxes only from one frame to the next (kitti-detector-stats' chains) cuts one flickering
ghost into several short chains and single boxes. Here an unmatched box joins the ghost whose last
box lies nearest within `link_m`, at most `max_gap` missed frames back (one-to-one, nearest first);
the rest start new ghosts. Both the emulator's fit (kitti-detector-stats) and the fidelity rows
use this one rule (docs/detector-false-positives.md)."""

import numpy as np

MAX_GAP = 2  # missed frames a ghost may skip and still be the same ghost
# A long ghost: PointRCNN's walls that fire for seconds, the false tracks every tracker confirms
# (about 15 per 1000 frames on both KITTI splits, with higher scores than the short ones).
LONG_BOXES = 15


def link_ghosts(frames_fp, link_m=1.0, max_gap=MAX_GAP):
    """frames_fp: per frame, an array (k, 2) of world BEV positions. Returns the ghosts, each a
    list of (frame_index, box_index) in frame order."""
    ghosts, live = [], []  # live: indices into ghosts that may still take a box
    for t, pts in enumerate(frames_fp):
        live = [g for g in live if t - ghosts[g][-1][0] <= max_gap + 1]
        taken_g, taken_p = set(), set()
        if live and len(pts):
            last = np.array([frames_fp[ghosts[g][-1][0]][ghosts[g][-1][1]] for g in live])
            d = np.linalg.norm(last[:, None, :] - pts[None, :, :], axis=2)
            for flat in np.argsort(d, axis=None, kind="stable"):
                i, j = divmod(int(flat), d.shape[1])
                if d[i, j] > link_m:
                    break
                if i in taken_g or j in taken_p:
                    continue
                taken_g.add(i)
                taken_p.add(j)
                ghosts[live[i]].append((t, j))
        for j in range(len(pts)):
            if j not in taken_p:
                ghosts.append([(t, j)])
                live.append(len(ghosts) - 1)
    return ghosts


def span(ghost):
    """Frames from the ghost's first box to its last, both included."""
    return ghost[-1][0] - ghost[0][0] + 1


def gaps(ghost):
    """Missed frames between consecutive boxes of the ghost."""
    return [b[0] - a[0] - 1 for a, b in zip(ghost, ghost[1:])]


def hit_rate(spans, hits):
    """Share of the frames strictly inside the spans (first and last excluded) with a box, over the
    ghosts of span >= 3 (spans, hits: per ghost): the emulator's per-frame detection probability
    of a phantom between its first and last report. None without such a ghost."""
    inner = [(h - 2, s - 2) for s, h in zip(spans, hits) if s >= 3]
    frames = sum(s for _, s in inner)
    return float(sum(h for h, _ in inner) / frames) if frames else None


def interior_hit_rate(ghosts):
    """hit_rate of a list of ghosts (1.0 without one of span >= 3)."""
    rate = hit_rate([span(g) for g in ghosts], [len(g) for g in ghosts])
    return 1.0 if rate is None else rate
