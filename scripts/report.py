#!/usr/bin/python3
"""Plots and report.html for a `slammot run` folder, or sweep_report.html for a sweep folder.

    report.py RUN_DIR            reads results.json and the run's CSV tables
    report.py --sweep SWEEP_DIR  reads sweep_curve.csv (written by `slammot sweep --merge`)

Plots are made with matplotlib from the CSV files. Without matplotlib the HTML is still written,
with the tables and a warning instead of the plots. Every file is written to a temporary name and
renamed, so an existing report stays whole if this script fails.
"""

import csv
import html
import json
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    HAVE_MPL = True
except ImportError:  # Debian: python3-matplotlib
    HAVE_MPL = False

TIMELINE_MAX_OBJECTS = 40


def warn(msg):
    print("report.py: warning: " + msg, file=sys.stderr)


def write_atomic(path, text):
    tmp = path + ".tmp"
    with open(tmp, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(tmp, path)


def save_fig(fig, path):
    tmp = path + ".tmp"
    fig.savefig(tmp, format="png", dpi=110, bbox_inches="tight")
    plt.close(fig)
    os.replace(tmp, path)


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def fnum(v):
    try:
        return float(v)
    except (TypeError, ValueError):
        return math.nan


def by_method(rows):
    out = {}
    for r in rows:
        out.setdefault(r["method"], []).append(r)
    return out


STYLES = [("o", "-"), ("s", "--"), ("^", ":"), ("D", "-."), ("v", "-"), ("P", "--")]


def series_style(i):
    """Marker and line style per series, so coinciding curves stay distinguishable."""
    marker, line = STYLES[i % len(STYLES)]
    return {"marker": marker, "linestyle": line, "ms": 5, "mfc": "none"}


def id_color(track_id):
    """Stable colour per track id (tab20 cycles), shared by the BEV and the timeline."""
    return plt.get_cmap("tab20")(int(track_id) % 20)


# ---------------------------------------------------------------- run plots


def bev_limits(ego, gt):
    """Axis limits around the ground truth (ego and objects) with a margin; estimates that run off
    are clipped rather than zooming the picture out."""
    xs = [fnum(r["gt_x"]) for r in ego] + [fnum(r["x"]) for r in gt if r["ignored"] != "1"]
    ys = [fnum(r["gt_y"]) for r in ego] + [fnum(r["y"]) for r in gt if r["ignored"] != "1"]
    xs = [v for v in xs if not math.isnan(v)] or [0.0]
    ys = [v for v in ys if not math.isnan(v)] or [0.0]
    margin = 10.0
    x0, x1 = min(xs) - margin, max(xs) + margin
    y0, y1 = min(ys) - margin, max(ys) + margin
    # At least 40 m across so a straight drive does not become a sliver.
    if y1 - y0 < 40.0:
        c = (y0 + y1) / 2
        y0, y1 = c - 20.0, c + 20.0
    if x1 - x0 < 40.0:
        c = (x0 + x1) / 2
        x0, x1 = c - 20.0, c + 20.0
    return x0, x1, y0, y1


def read_static_map(run_dir):
    """x, y of the static map's structure (0.3-4 m above the ego start), or None: static_map.pcd
    is PCL binary with FIELDS x y z (float32)."""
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


def plot_bev(run_dir, methods, ego, tracks, gt):
    ego_m, tracks_m = by_method(ego), by_method(tracks)
    static_map = read_static_map(run_dir)
    x0, x1, y0, y1 = bev_limits(ego_m.get(methods[0], []) if methods else [], gt)
    ratio = (x1 - x0) / (y1 - y0)
    n = len(methods)
    cols = max(1, min(n, 1 if ratio > 2.5 else 2 if ratio > 1.2 else 3))
    rows = (n + cols - 1) // cols
    panel_w = 17.0 / cols
    panel_h = min(9.0, max(3.0, panel_w / ratio)) + 0.8
    fig, axes = plt.subplots(rows, cols, figsize=(17.0, panel_h * rows), squeeze=False)
    gt_paths = {}
    for r in gt:
        if r["ignored"] == "1":
            continue
        gt_paths.setdefault(r["gt_id"], ([], []))
        gt_paths[r["gt_id"]][0].append(fnum(r["x"]))
        gt_paths[r["gt_id"]][1].append(fnum(r["y"]))
    for i, m in enumerate(methods):
        ax = axes[i // cols][i % cols]
        if static_map is not None:
            ax.scatter(static_map[0], static_map[1], s=1.0, c="0.55", marker=".", linewidths=0,
                       zorder=0, rasterized=True)
        for xs, ys in gt_paths.values():
            ax.plot(xs, ys, color="0.82", lw=3.0, zorder=1)
        paths = {}
        for r in tracks_m.get(m, []):
            paths.setdefault(r["track_id"], ([], []))
            paths[r["track_id"]][0].append(fnum(r["x"]))
            paths[r["track_id"]][1].append(fnum(r["y"]))
        for tid, (xs, ys) in paths.items():
            ax.plot(xs, ys, color=id_color(tid), lw=1.2, zorder=2)
            ax.plot(xs[-1:], ys[-1:], "o", color=id_color(tid), ms=3, zorder=2)
        e = ego_m.get(m, [])
        ax.plot([fnum(r["gt_x"]) for r in e], [fnum(r["gt_y"]) for r in e], "k-", lw=2.2,
                label="ego ground truth", zorder=3)
        ax.plot([fnum(r["est_x"]) for r in e], [fnum(r["est_y"]) for r in e], "--",
                color="tab:red", lw=1.6, label="ego estimate", zorder=4)
        if e:
            ax.plot(fnum(e[0]["gt_x"]), fnum(e[0]["gt_y"]), "k^", ms=8, label="start", zorder=5)
        ax.set_xlim(x0, x1)
        ax.set_ylim(y0, y1)
        ax.set_aspect("equal", adjustable="box")
        ax.set_title(f"{m}: {len(paths)} tracks (colour = track id)")
        ax.set_xlabel("x east [m]")
        ax.set_ylabel("y north [m]")
        ax.grid(alpha=0.3)
        ax.legend(loc="best", fontsize=8)
    for j in range(n, rows * cols):
        axes[j // cols][j % cols].axis("off")
    fig.suptitle("Bird's-eye view: ego trajectory and object tracks (grey: GT objects"
                 + ("; dots: static map" if static_map is not None else "") + ")")
    save_fig(fig, os.path.join(run_dir, "bev.png"))
    return "bev.png"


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
        tid = r["track_id"]
        segs.setdefault((y, tid), []).append(f)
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
    name = f"timeline_{method}.png"
    save_fig(fig, os.path.join(run_dir, name))
    return name


def plot_ego_error(run_dir, methods, ego):
    ego_m = by_method(ego)
    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(11, 6), sharex=True)
    for m in methods:
        e = ego_m.get(m, [])
        t = [fnum(r["stamp_s"]) for r in e]
        ax1.plot(t, [fnum(r["trans_err_m"]) for r in e], label=m)
        ax2.plot(t, [math.degrees(fnum(r["yaw_err_rad"])) for r in e], label=m)
    ax1.set_ylabel("translation error [m]")
    ax2.set_ylabel("rotation error [deg]")
    ax2.set_xlabel("time [s]")
    ax1.set_title("Ego error over time (estimate aligned at the known start)")
    for ax in (ax1, ax2):
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    save_fig(fig, os.path.join(run_dir, "ego_error.png"))
    return "ego_error.png"


def plot_recovery(run_dir, methods, recovery):
    rec_m = by_method(recovery)
    if not any(rec_m.get(m) for m in methods):
        return None
    fig, ax = plt.subplots(figsize=(9, 4.5))
    for i, m in enumerate(methods):
        rows = sorted(rec_m.get(m, []), key=lambda r: int(r["gap_frames"]))
        ax.plot([int(r["gap_frames"]) for r in rows], [fnum(r["recovered"]) for r in rows],
                label=m, **series_style(i))
    ax.set_xlabel("gap length k [missed frames]")
    ax.set_ylabel("ID recovered after the gap")
    ax.set_ylim(-0.05, 1.05)
    ax.set_title("ID recovery after k consecutive missed detections")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_fig(fig, os.path.join(run_dir, "id_recovery.png"))
    return "id_recovery.png"


def plot_timing(run_dir, methods, timing):
    tm = by_method(timing)
    fig, ax = plt.subplots(figsize=(11, 3.8))
    for m in methods:
        rows = tm.get(m, [])
        ax.plot([int(r["frame"]) for r in rows], [fnum(r["core_ms"]) for r in rows], lw=0.8,
                label=f"{m} core")
    if methods and tm.get(methods[0]):
        rows = tm[methods[0]]
        ax.plot([int(r["frame"]) for r in rows], [fnum(r["sim_ms"]) for r in rows], "k:", lw=0.8,
                label="simulation + detector")
    ax.set_xlabel("frame")
    ax.set_ylabel("ms")
    ax.set_title("Time per frame")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    save_fig(fig, os.path.join(run_dir, "timing.png"))
    return "timing.png"


# ---------------------------------------------------------------- HTML


def cell(v, fmt):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    try:
        return fmt.format(v)
    except (TypeError, ValueError):
        return html.escape(str(v))


def metrics_table(results):
    head = ["method", "MOTA", "MOTP", "HOTA", "DetA", "AssA", "IDSW", "FRAG", "recall",
            "precision", "ATE RMSE [m]", "ATE mean [m]", "ego NEES (95 % band)", "odometry", "association", "solve",
            "core", "sim"]
    out = ["<table><tr>" + "".join(f"<th>{h}</th>" for h in head) + "</tr>"]
    for m in results.get("methods", []):
        t = m.get("timing_ms", {})
        vals = [html.escape(m["method"]), cell(m.get("mota"), "{:.4f}"),
                cell(m.get("motp"), "{:.4f}"), cell(m.get("hota"), "{:.4f}"),
                cell(m.get("deta"), "{:.4f}"), cell(m.get("assa"), "{:.4f}"),
                cell(m.get("idsw"), "{}"), cell(m.get("frag"), "{}"),
                cell(m.get("recall"), "{:.4f}"), cell(m.get("precision"), "{:.4f}"),
                cell(m.get("ate_rmse"), "{:.3f}"), cell(m.get("ate_mean"), "{:.3f}"),
                cell(m.get("ego_nees_mean"), "{:.2f}") + " (" + cell(m.get("ego_nees_band_low"), "{:.2f}")
                + "-" + cell(m.get("ego_nees_band_high"), "{:.2f}") + ")"]
        vals += [cell(t.get(k), "{:.2f}") for k in
                 ("odometry_ms", "association_ms", "solve_ms", "core_ms", "sim_ms")]
        out.append("<tr>" + "".join(f"<td>{v}</td>" for v in vals) + "</tr>")
    out.append("</table><p class='note'>Times in ms per frame. ATE unaligned from the known "
               "start.</p>")
    return "\n".join(out)


def recovery_table(results):
    ks = sorted({int(k) for m in results.get("methods", []) for k in m.get("id_recovery", {})})
    if not ks:
        return "<p>No detection gaps in this run.</p>"
    out = ["<table><tr><th>method</th>" + "".join(f"<th>k={k}</th>" for k in ks) + "</tr>"]
    for m in results.get("methods", []):
        rec = m.get("id_recovery", {})
        out.append(f"<tr><td>{html.escape(m['method'])}</td>" +
                   "".join(f"<td>{cell(rec.get(str(k)), '{:.2f}')}</td>" for k in ks) + "</tr>")
    out.append("</table>")
    return "\n".join(out)


STYLE = """<style>
body{font-family:sans-serif;margin:24px;color:#222;max-width:1500px}
table{border-collapse:collapse;margin:8px 0}
td,th{border:1px solid #bbb;padding:3px 8px;text-align:right;font-size:13px}
th{background:#eee} td:first-child{text-align:left;font-weight:bold}
img{max-width:100%;border:1px solid #ddd;margin:6px 0}
.warn{background:#fff3cd;border:1px solid #e0b000;padding:8px;margin:8px 0}
.note{color:#666;font-size:12px}
</style>"""


def page(title, body):
    return (f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>{html.escape(title)}"
            f"</title>{STYLE}</head><body>\n{body}\n</body></html>\n")


def images_html(images):
    return "\n".join(f"<h2>{html.escape(cap)}</h2><img src='{html.escape(name)}' alt='{cap}'>"
                     for cap, name in images if name)


def run_report(run_dir):
    path = os.path.join(run_dir, "results.json")
    with open(path, encoding="utf-8") as f:
        results = json.load(f)
    methods = [m["method"] for m in results.get("methods", [])]
    body = [f"<h1>slammot run: {html.escape(str(results.get('scenario')))}</h1>",
            f"<p>seed {html.escape(str(results.get('seed')))}, methods: "
            f"{html.escape(', '.join(methods))}</p>"]
    images = []
    if HAVE_MPL:
        ego = read_csv(os.path.join(run_dir, "ego_error.csv"))
        tracks = read_csv(os.path.join(run_dir, "tracks.csv"))
        gt = read_csv(os.path.join(run_dir, "gt_objects.csv"))
        timeline = by_method(read_csv(os.path.join(run_dir, "id_timeline.csv")))
        images.append(("Bird's-eye view", plot_bev(run_dir, methods, ego, tracks, gt)))
        images.append(("ID recovery vs gap length",
                       plot_recovery(run_dir, methods,
                                     read_csv(os.path.join(run_dir, "id_recovery.csv")))))
        for m in methods:
            images.append((f"ID timeline: {m}", plot_timeline(run_dir, m, timeline.get(m, []))))
        images.append(("Ego error over time", plot_ego_error(run_dir, methods, ego)))
        images.append(("Time per frame",
                       plot_timing(run_dir, methods, read_csv(os.path.join(run_dir,
                                                                           "timing.csv")))))
    else:
        warn("matplotlib not found (install python3-matplotlib): report without plots")
        body.append("<div class='warn'>matplotlib was not available: plots omitted "
                    "(install python3-matplotlib and rerun scripts/report.py).</div>")
    body += ["<h2>Metrics</h2>", metrics_table(results), "<h2>ID recovery rate per gap length</h2>",
             recovery_table(results), images_html(images)]
    csvs = sorted(f for f in os.listdir(run_dir) if f.endswith(".csv"))
    body.append("<h2>Data</h2><p>" + " ".join(f"<a href='{c}'>{c}</a>" for c in csvs) +
                " <a href='results.json'>results.json</a></p>")
    write_atomic(os.path.join(run_dir, "report.html"), page("slammot run report", "\n".join(body)))


# ---------------------------------------------------------------- sweep


def sweep_report(sweep_dir):
    rows = read_csv(os.path.join(sweep_dir, "sweep_curve.csv"))
    if not rows:
        raise SystemExit(f"report.py: {sweep_dir}/sweep_curve.csv is missing or empty")
    study = {}
    if os.path.exists(os.path.join(sweep_dir, "study.json")):
        with open(os.path.join(sweep_dir, "study.json"), encoding="utf-8") as f:
            study = json.load(f)
    fixed = {"method", "runs", "idsw_mean", "idsw_std", "id_recovery_at_k_mean",
             "id_recovery_mean", "mota_mean", "hota_mean"}
    axes = [k for k in rows[0].keys() if k not in fixed]
    curve_axis = study.get("curve_axis") or ("gap_length" if "gap_length" in axes else axes[0]
                                             if axes else "")
    others = [a for a in axes if a != curve_axis]
    body = [f"<h1>slammot sweep: {html.escape(str(study.get('name', sweep_dir)))}</h1>",
            f"<p>scenario {html.escape(str(study.get('scenario', '?')))}; curve axis "
            f"<b>{html.escape(curve_axis)}</b>; seeds averaged.</p>"]
    images = []
    if HAVE_MPL and curve_axis:
        series = {}
        for r in rows:
            label = r["method"] + "".join(f", {a}={r[a]}" for a in others)
            series.setdefault(label, []).append(r)
        fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(14, 5))
        for i, (label, rs) in enumerate(series.items()):
            rs.sort(key=lambda r: fnum(r[curve_axis]))
            x = [fnum(r[curve_axis]) for r in rs]
            rec = [fnum(r["id_recovery_at_k_mean"]) for r in rs]
            if all(math.isnan(v) for v in rec):
                rec = [fnum(r["id_recovery_mean"]) for r in rs]
            ax1.plot(x, rec, label=label, **series_style(i))
            ax2.errorbar(x, [fnum(r["idsw_mean"]) for r in rs],
                         yerr=[fnum(r["idsw_std"]) for r in rs], capsize=2, label=label,
                         **series_style(i))
        ax1.set_ylabel("ID recovery after a gap of k frames")
        ax1.set_ylim(-0.05, 1.05)
        ax2.set_ylabel("ID switches (mean over seeds, +-1 sd)")
        for ax in (ax1, ax2):
            ax.set_xlabel(curve_axis + " [frames]" if "gap" in curve_axis else curve_axis)
            ax.grid(alpha=0.3)
            ax.legend(fontsize=7)
        fig.suptitle("Missed-detection stress study")
        save_fig(fig, os.path.join(sweep_dir, "sweep_curves.png"))
        images.append(("ID recovery and IDSW vs " + curve_axis, "sweep_curves.png"))
    elif not HAVE_MPL:
        warn("matplotlib not found (install python3-matplotlib): sweep report without plots")
        body.append("<div class='warn'>matplotlib was not available: plots omitted.</div>")
    head = axes + ["method", "runs", "IDSW", "IDSW sd", "IDrec@k", "IDrec", "MOTA", "HOTA"]
    table = ["<table><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in head) + "</tr>"]
    for r in rows:
        vals = [html.escape(r[a]) for a in axes] + [
            html.escape(r["method"]), r["runs"], cell(fnum(r["idsw_mean"]), "{:.1f}"),
            cell(fnum(r["idsw_std"]), "{:.1f}"), cell(fnum(r["id_recovery_at_k_mean"]), "{:.3f}"),
            cell(fnum(r["id_recovery_mean"]), "{:.3f}"), cell(fnum(r["mota_mean"]), "{:.4f}"),
            cell(fnum(r["hota_mean"]), "{:.4f}")]
        table.append("<tr>" + "".join(f"<td>{v}</td>" for v in vals) + "</tr>")
    table.append("</table>")
    body += [images_html(images), "<h2>Table</h2>", "\n".join(table),
             "<p><a href='sweep_curve.csv'>sweep_curve.csv</a> "
             "<a href='sweep_runs.csv'>sweep_runs.csv</a></p>"]
    write_atomic(os.path.join(sweep_dir, "sweep_report.html"),
                 page("slammot sweep report", "\n".join(body)))


def main(argv):
    if len(argv) == 3 and argv[1] == "--sweep":
        sweep_report(argv[2])
    elif len(argv) == 2 and not argv[1].startswith("-"):
        run_report(argv[1])
    else:
        print(__doc__, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
