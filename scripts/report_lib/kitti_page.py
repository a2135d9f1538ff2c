"""report.html of a `slammot kitti` folder (results.json) or a `slammot eval --out` folder
(eval.json): per-class tables, the sAMOTA curve (sMOTA over the recall sweep) and per-sequence bars,
all from the JSON the command wrote."""

import math
import os

from .common import (HAVE_MPL, cell, coincide_note, coinciding, data_links, esc, figure,
                     key_values, legend_label, no_mpl_warning, page, plt, read_json, save_fig,
                     section, series_style, table, write_atomic)

CLASS_ORDER = ["car", "pedestrian", "cyclist"]
HATCHES = ["", "//", "..", "xx", "\\\\", "++", "oo"]
MOTA_FLOOR = -1.0  # per-sequence bars below it are cut there and labelled with their value


def by_class(methods):
    """class -> [(method, evaluation)] over every method's evaluations, in class order."""
    out = {}
    for m in methods:
        for e in m.get("evaluations", []):
            out.setdefault(e["class"], []).append((m["method"], e))
    return dict(sorted(out.items(), key=lambda kv: CLASS_ORDER.index(kv[0])
                       if kv[0] in CLASS_ORDER else 99))


def class_table(evals):
    head = ["method", "IoU", "MOTA", "MOTP", "HOTA", "DetA", "AssA", "IDF1", "IDSW", "FRAG", "TP",
            "FP", "FN", "recall", "precision", "sAMOTA", "AMOTA", "AMOTP", "best MOTA"]
    rows = []
    for method, e in evals:
        c, s = e.get("combined", {}), e.get("sweep", {})
        row = [esc(method), cell(e.get("iou_threshold"), "{:.2f}")]
        if not e.get("has_ground_truth", True):
            rows.append(row + [f"no ground truth (FP {esc(c.get('fp', '?'))})"] +
                        [""] * (len(head) - 3))
            continue
        row += [cell(c.get(k), "{:.4f}") for k in ("mota", "motp", "hota", "deta", "assa", "idf1")]
        row += [cell(c.get(k), "{}") for k in ("idsw", "frag", "tp", "fp", "fn")]
        row += [cell(c.get(k), "{:.4f}") for k in ("recall", "precision")]
        row += [cell(s.get(k), "{:.4f}") for k in ("samota", "amota", "amotp", "best_mota")]
        rows.append(row)
    return table(head, rows)


def plot_samota(folder, cls, evals):
    """sMOTA over the sweep's recall points, one panel per IoU threshold."""
    thresholds = sorted({e["iou_threshold"] for _, e in evals if e.get("sweep")})
    if not thresholds:
        return None, {}
    fig, axes = plt.subplots(1, len(thresholds), figsize=(6.5 * len(thresholds), 4.5),
                             squeeze=False)
    twins = {}
    for ax, thr in zip(axes[0], thresholds):
        series, samota = [], {}
        for method, e in evals:
            if e["iou_threshold"] != thr or not e.get("sweep"):
                continue
            pts = e["sweep"].get("points", [])
            series.append((method, [p["recall"] for p in pts], [p["smota"] for p in pts]))
            samota[method] = e["sweep"].get("samota", math.nan)
        t = coinciding(series)
        twins.update(t)
        for i, (method, xs, ys) in enumerate(series):
            ax.plot(xs, ys, label=f"{legend_label(method, t)}: sAMOTA {samota[method]:.4f}",
                    **series_style(i))
        ax.set_xlim(0, 1.02)
        ax.set_ylim(-0.05, 1.02)
        ax.set_xlabel("recall (score-threshold sweep)")
        ax.set_ylabel("sMOTA")
        ax.set_title(f"{cls}, 3D IoU {thr:g}")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="lower left")
    fig.suptitle(f"sAMOTA curve, {cls}: sMOTA at each recall of the sweep (sAMOTA = the mean)")
    return save_fig(fig, os.path.join(folder, f"samota_{cls}.png")), twins


def plot_sequences(folder, cls, evals):
    """MOTA and HOTA per sequence and method, at the first IoU threshold."""
    thr = min(e["iou_threshold"] for _, e in evals)
    chosen = [(m, e) for m, e in evals if e["iou_threshold"] == thr]
    seqs = [s["sequence"] for s in chosen[0][1].get("sequences", [])]
    if not seqs:
        return None
    fig, axes = plt.subplots(2, 1, figsize=(max(8.0, 1.0 + 0.9 * len(seqs) * len(chosen) ** 0.5),
                                            6.5), sharex=True)
    width = 0.8 / len(chosen)
    for ax, key in zip(axes, ("mota", "hota")):
        for i, (method, e) in enumerate(chosen):
            per = {s["sequence"]: s for s in e.get("sequences", [])}
            vals = [per[q].get(key, math.nan) if per.get(q, {}).get("has_ground_truth", True)
                    else math.nan for q in seqs]
            ax.bar([j + (i - (len(chosen) - 1) / 2) * width for j in range(len(seqs))], vals,
                   width, label=method, color=f"C{i % 10}", hatch=HATCHES[i % len(HATCHES)],
                   edgecolor="k", linewidth=0.4)
        lo = min([v for v in ax.get_ylim()] + [0.0])
        if lo < MOTA_FLOOR:  # a few runaway sequences would squash every other bar
            ax.set_ylim(MOTA_FLOOR, 1.05)
            for bar in ax.patches:
                if bar.get_height() < MOTA_FLOOR:
                    ax.text(bar.get_x() + bar.get_width() / 2, MOTA_FLOOR * 0.97,
                            f"{bar.get_height():.1f}", ha="center", va="bottom", fontsize=7,
                            rotation=90, bbox={"fc": "w", "ec": "none", "pad": 0.5})
        ax.set_ylabel(key.upper())
        ax.axhline(0.0, color="k", lw=0.6)
        ax.grid(axis="y", alpha=0.3)
    axes[0].legend(fontsize=8, ncol=min(len(chosen), 5))
    axes[1].set_xticks(range(len(seqs)))
    axes[1].set_xticklabels(seqs)
    axes[1].set_xlabel("sequence (no bar: no ground truth of the class)")
    axes[0].set_title(f"Per sequence, {cls}, 3D IoU {thr:g}")
    return save_fig(fig, os.path.join(folder, f"sequences_{cls}.png"))


def class_sections(folder, methods):
    out = []
    for cls, evals in by_class(methods).items():
        body = [class_table(evals)]
        if not any(e.get("has_ground_truth", True) for _, e in evals):
            body.append(f"<p class='note'>No {esc(cls)} ground truth in these sequences: no "
                        "curve, no bars.</p>")
        elif HAVE_MPL:
            png, twins = plot_samota(folder, cls, evals)
            body.append(figure(f"sAMOTA curve: {cls}", png, coincide_note(twins)) if png else
                        "<p class='note'>No sAMOTA sweep (run with the sweep to get the "
                        "curve).</p>")
            body.append(figure(f"Per-sequence MOTA and HOTA: {cls}",
                               plot_sequences(folder, cls, evals)))
        out.append(section(f"class-{cls}", f"Class {cls}", "\n".join(body)))
    return "\n".join(out)


def timing_table(results):
    rows = [[esc(m["method"]), cell(m.get("frames"), "{}"), cell(m.get("replay_s"), "{:.2f}"),
             cell(m.get("ms_per_frame"), "{:.2f}"),
             cell(m.get("timing_ms", {}).get("core_ms"), "{:.2f}")]
            for m in results.get("methods", [])]
    return table(["method", "frames", "replay [s]", "ms per frame", "core ms per frame"], rows)


def kitti_report(folder):
    r = read_json(os.path.join(folder, "results.json"))
    seqs = ", ".join(f"{s['sequence']} ({s['num_frames']} frames)" for s in r.get("sequences", []))
    facts = [("root", r.get("root")), ("detections", r.get("detections")),
             ("sequences", seqs), ("mode", f"{r.get('mode')}: {r.get('mode_detail', '')}"),
             ("ego motion", r.get("ego_motion")), ("score calibration", r.get("score_calibration")),
             ("calibration note", r.get("score_calibration_note")),
             ("raw score range", r.get("raw_score_range")),
             ("detections", r.get("detections_total")), ("version", r.get("version"))]
    config = [("IoU thresholds", sorted({e["iou_threshold"] for m in r.get("methods", [])
                                         for e in m.get("evaluations", [])})),
              ("methods", ", ".join(m["method"] for m in r.get("methods", [])))]
    config += [(k, r.get(k) or "{} (defaults: no --set)") for k in
               ("tracker_yaml", "odometry_yaml", "joint_yaml")]
    methods = r.get("methods", [])
    name = os.path.basename(str(r.get("detections", "")).rstrip("/"))
    body = [f"<h1>slammot kitti: {esc(name)}, {len(r.get('sequences', []))} sequences</h1>",
            section("run", "Replay", key_values(facts)),
            section("timing", "Timing", timing_table(r))]
    if not any(m.get("evaluations") for m in methods):
        body.append("<p>No label_02 for every sequence: nothing scored.</p>")
    elif not HAVE_MPL:
        body.append(no_mpl_warning("kitti report"))
    body += [class_sections(folder, methods),
             section("configuration", "Configuration (resolved)", key_values(config)),
             section("data", "Data", data_links(folder, ["results.json", "table.txt"]) +
                     "<p>" + " ".join(f"<a href=\"{esc(m['method'])}/\">{esc(m['method'])}/</a>"
                                      for m in methods) + "</p>")]
    write_atomic(os.path.join(folder, "report.html"), page("slammot kitti report", "\n".join(body)))


def eval_report(folder):
    r = read_json(os.path.join(folder, "eval.json"))
    parts = str(r.get("results", "results")).rstrip("/").split("/")
    # <method>/data is how `slammot kitti` lays out results: name the method, not "data".
    name = "/".join(parts[-2:]) if parts[-1] == "data" and len(parts) > 1 else parts[-1]
    methods = [{"method": name, "evaluations": r.get("classes", [])}]
    facts = [("ground truth", r.get("gt")), ("results", r.get("results")),
             ("similarity", r.get("similarity")), ("threshold", r.get("iou_threshold")),
             ("classes", ", ".join(c["class"] for c in r.get("classes", []))),
             ("version", r.get("version"))]
    body = [f"<h1>slammot eval: {esc(name)}</h1>", section("run", "Evaluation", key_values(facts))]
    if not HAVE_MPL:
        body.append(no_mpl_warning("eval report"))
    body += [class_sections(folder, methods),
             section("data", "Data", data_links(folder, ["eval.json"]))]
    write_atomic(os.path.join(folder, "report.html"), page("slammot eval report", "\n".join(body)))
