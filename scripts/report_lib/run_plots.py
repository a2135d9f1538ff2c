"""The plots of a `slammot run` folder, each from the CSV tables the run wrote."""

import math
import os

from .common import (MaxNLocator, by_method, coinciding, fnum, legend_label, plt, save_fig,
                     series_style, warn)

TIMELINE_MAX_OBJECTS = 40


def id_color(track_id):
    """Stable colour per id (tab20 cycles), shared by the BEV and the timeline."""
    return plt.get_cmap("tab20")(int(track_id) % 20)


def bev_limits(ego, gt):
    """Limits around the ground truth (ego and objects) with a margin; estimates that run off are
    clipped rather than zooming the picture out."""
    xs = [fnum(r["gt_x"]) for r in ego] + [fnum(r["x"]) for r in gt if r["ignored"] != "1"]
    ys = [fnum(r["gt_y"]) for r in ego] + [fnum(r["y"]) for r in gt if r["ignored"] != "1"]
    xs = [v for v in xs if not math.isnan(v)] or [0.0]
    ys = [v for v in ys if not math.isnan(v)] or [0.0]
    margin = 10.0
    return min(xs) - margin, max(xs) + margin, min(ys) - margin, max(ys) + margin


def fit_limits(x0, x1, y0, y1, panel_ratio):
    """Widens the shorter side so the data's width/height equals the panel's: with equal axis
    scales the axes then fill their panel (no blank band above or below them)."""
    w, h = x1 - x0, y1 - y0
    if w / h > panel_ratio:
        c, h = (y0 + y1) / 2, w / panel_ratio
        return x0, x1, c - h / 2, c + h / 2
    c, w = (x0 + x1) / 2, h * panel_ratio
    return c - w / 2, c + w / 2, y0, y1


def read_static_map(run_dir):
    """x, y of the static map's structure (0.3-4 m above the ground), or None: static_map.pcd is
    PCL binary with FIELDS x y z (float32)."""
    path = os.path.join(run_dir, "static_map.pcd")
    if not os.path.exists(path):
        return None
    try:
        import numpy as np
        with open(path, "rb") as f:
            header = {}
            while True:
                line = f.readline()
                if not line:
                    raise ValueError("no DATA line")
                key, _, value = line.decode("ascii", "replace").strip().partition(" ")
                header[key] = value
                if key == "DATA":
                    break
            if header.get("FIELDS") != "x y z" or header.get("TYPE") != "F F F" or header["DATA"] != "binary":
                raise ValueError("expected binary float x y z")
            n = int(header["POINTS"])
            xyz = np.frombuffer(f.read(12 * n), dtype="<f4", count=3 * n).reshape(n, 3)
    except (OSError, ValueError, KeyError) as e:
        warn(f"static_map.pcd not drawn: {e}")
        return None
    ground = float(np.percentile(xyz[:, 2], 5)) if len(xyz) else 0.0
    keep = (xyz[:, 2] > ground + 0.3) & (xyz[:, 2] < ground + 4.0)
    return xyz[keep, 0], xyz[keep, 1]


def bev_panel(ax, m, tracks, e, gt_paths, static_map, limits):
    if static_map is not None:
        ax.scatter(static_map[0], static_map[1], s=1.0, c="0.55", marker=".", linewidths=0,
                   zorder=0, rasterized=True)
    for xs, ys in gt_paths.values():
        ax.plot(xs, ys, color="0.82", lw=3.0, zorder=1)
    paths = {}
    for r in tracks:
        paths.setdefault(r["track_id"], ([], []))
        paths[r["track_id"]][0].append(fnum(r["x"]))
        paths[r["track_id"]][1].append(fnum(r["y"]))
    for tid, (xs, ys) in paths.items():
        ax.plot(xs, ys, color=id_color(tid), lw=1.2, zorder=2)
        ax.plot(xs[-1:], ys[-1:], "o", color=id_color(tid), ms=3, zorder=2)
    ax.plot([fnum(r["gt_x"]) for r in e], [fnum(r["gt_y"]) for r in e], "k-", lw=2.2,
            label="ego ground truth", zorder=3)
    ax.plot([fnum(r["est_x"]) for r in e], [fnum(r["est_y"]) for r in e], "--",
            color="tab:red", lw=1.6, label="ego estimate", zorder=4)
    if e:
        ax.plot(fnum(e[0]["gt_x"]), fnum(e[0]["gt_y"]), "k^", ms=8, label="start", zorder=5)
    ax.set_xlim(limits[0], limits[1])
    ax.set_ylim(limits[2], limits[3])
    ax.set_aspect("equal", adjustable="box")
    ax.set_title(f"{m}: {len(paths)} tracks (colour = track id)")
    ax.set_xlabel("x east [m]")
    ax.set_ylabel("y north [m]")
    ax.grid(alpha=0.3)
    ax.legend(loc="best", fontsize=8)


def plot_bev(run_dir, methods, ego, tracks, gt):
    ego_m, tracks_m = by_method(ego), by_method(tracks)
    static_map = read_static_map(run_dir)
    x0, x1, y0, y1 = bev_limits(ego_m.get(methods[0], []) if methods else [], gt)
    ratio = (x1 - x0) / (y1 - y0)
    n = max(1, len(methods))
    cols = max(1, min(n, 1 if ratio > 2.5 else 2 if ratio > 1.2 else 3))
    rows = (n + cols - 1) // cols
    panel_w = 17.0 / cols
    panel_h = min(9.0, max(3.0, panel_w / ratio))
    limits = fit_limits(x0, x1, y0, y1, panel_w / panel_h)
    fig, axes = plt.subplots(rows, cols, figsize=(17.0, panel_h * rows + 0.9 * rows),
                             squeeze=False, layout="constrained")
    gt_paths = {}
    for r in gt:
        if r["ignored"] == "1":
            continue
        gt_paths.setdefault(r["gt_id"], ([], []))
        gt_paths[r["gt_id"]][0].append(fnum(r["x"]))
        gt_paths[r["gt_id"]][1].append(fnum(r["y"]))
    for i, m in enumerate(methods):
        bev_panel(axes[i // cols][i % cols], m, tracks_m.get(m, []), ego_m.get(m, []), gt_paths,
                  static_map, limits)
    for j in range(len(methods), rows * cols):
        axes[j // cols][j % cols].axis("off")
    fig.suptitle("Bird's-eye view: ego trajectory and object tracks (grey: GT objects"
                 + ("; dots: static map" if static_map is not None else "") + ")")
    return save_fig(fig, os.path.join(run_dir, "bev.png"))


def timeline_objects(timeline_rows):
    """GT objects to show: the longest-lived ones (they carry the gaps worth looking at)."""
    frames = {}
    for r in timeline_rows:
        frames[r["gt_id"]] = frames.get(r["gt_id"], 0) + 1
    ids = sorted(frames, key=lambda g: (-frames[g], int(g)))[:TIMELINE_MAX_OBJECTS]
    return sorted(ids, key=int)


def plot_timeline(run_dir, method, rows):
    ids = timeline_objects(rows)
    if not ids:
        return None
    row_of = {g: i for i, g in enumerate(ids)}
    fig, ax = plt.subplots(figsize=(12, 0.28 * len(ids) + 1.8))
    segs = {}
    for r in rows:
        if r["gt_id"] not in row_of:
            continue
        y = row_of[r["gt_id"]]
        f = int(r["frame"])
        segs.setdefault((y, r["track_id"]), []).append(f)
        if r["detected"] == "0":
            ax.plot([f, f], [y - 0.42, y - 0.3], color="tab:red", lw=1.0)
    for (y, tid), fs in segs.items():
        fs.sort()
        start = prev = fs[0]
        for f in fs[1:] + [None]:
            if f is not None and f == prev + 1:
                prev = f
                continue
            color = "0.85" if tid == "-1" else id_color(tid)
            ax.broken_barh([(start - 0.5, prev - start + 1)], (y - 0.28, 0.56), color=color)
            if tid != "-1" and prev - start >= 8:
                ax.text((start + prev) / 2, y, tid, ha="center", va="center", fontsize=6)
            if f is not None:
                start = prev = f
    ax.set_yticks(range(len(ids)))
    ax.set_yticklabels([f"gt {g}" for g in ids], fontsize=7)
    ax.set_ylim(len(ids) - 0.5, -0.5)
    ax.set_xlabel("frame")
    ax.set_title(f"{method}: which track followed each GT object (colour/number = track id, "
                 "grey = not followed, red tick = missed detection)")
    ax.grid(axis="x", alpha=0.3)
    return save_fig(fig, os.path.join(run_dir, f"timeline_{method}.png"))


def plot_lines(ax, series, **kw):
    """Draws (label, xs, ys) series with one style each; returns {label: identical earlier label}."""
    twins = coinciding(series)
    for i, (label, xs, ys) in enumerate(series):
        style = series_style(i)
        style.update(kw)
        ax.plot(xs, ys, label=legend_label(label, twins), **style)
    return twins


def plot_ego_error(run_dir, methods, ego):
    ego_m = by_method(ego)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(11, 6), sharex=True)
    def series(col, f):
        return [(m, [fnum(r["stamp_s"]) for r in ego_m.get(m, [])],
                 [f(fnum(r[col])) for r in ego_m.get(m, [])]) for m in methods]
    twins = plot_lines(ax1, series("trans_err_m", float), ms=3, markevery=0.1, lw=1.0)
    twins.update(plot_lines(ax2, series("yaw_err_rad", math.degrees), ms=3, markevery=0.1,
                            lw=1.0))
    ax1.set_ylabel("translation error [m]")
    ax2.set_ylabel("rotation error [deg]")
    ax2.set_xlabel("time [s]")
    ax1.set_title("Ego error over time (estimate aligned at the known start)")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    return save_fig(fig, os.path.join(run_dir, "ego_error.png")), twins


def plot_recovery(run_dir, methods, recovery):
    """Rate per gap length k: integer k only, no line across a k a method has no gap of, and
    methods with the same rates offset a little sideways so each stays visible."""
    rec_m = by_method(recovery)
    if not any(rec_m.get(m) for m in methods):
        return None, {}
    ks = sorted({int(r["gap_frames"]) for r in recovery})
    full = list(range(ks[0], ks[-1] + 1))
    series = []
    for m in methods:
        rate = {int(r["gap_frames"]): fnum(r["recovered"]) for r in rec_m.get(m, [])}
        series.append((m, full, [rate.get(k, math.nan) for k in full]))
    twins = coinciding(series)
    fig, ax = plt.subplots(figsize=(9, 4.5))
    width = min(0.3, 0.06 * len(methods))
    for i, (m, xs, ys) in enumerate(series):
        dx = (i - (len(methods) - 1) / 2) * width / max(1, len(methods) - 1)
        ax.plot([x + dx for x in xs], ys, label=legend_label(m, twins), **series_style(i))
    ax.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax.set_xlabel("gap length k [missed frames] (methods offset sideways)")
    ax.set_ylabel("ID recovered after the gap")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("ID recovery after k consecutive missed detections")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save_fig(fig, os.path.join(run_dir, "id_recovery.png")), twins


def plot_timing(run_dir, methods, timing):
    tm = by_method(timing)
    fig, ax = plt.subplots(figsize=(11, 3.8))
    series = [(f"{m} core", [int(r["frame"]) for r in tm.get(m, [])],
               [fnum(r["core_ms"]) for r in tm.get(m, [])]) for m in methods]
    plot_lines(ax, series, lw=0.8, marker=None)
    if methods and tm.get(methods[0]):
        rows = tm[methods[0]]
        ax.plot([int(r["frame"]) for r in rows], [fnum(r["sim_ms"]) for r in rows], "k:", lw=0.8,
                label="simulation + detector")
    ax.set_xlabel("frame")
    ax.set_ylabel("ms")
    ax.set_title("Time per frame")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return save_fig(fig, os.path.join(run_dir, "timing.png"))
