"""sweep_report.html of a sweep folder, from sweep_curve.csv (`slammot sweep --merge`)."""

import math
import os

from .common import (HAVE_MPL, cell, esc, figure, fnum, no_mpl_warning, page, plt, read_csv,
                     read_json, save_fig, series_style, table, write_atomic)

FIXED = {"method", "runs", "idsw_mean", "idsw_std", "id_recovery_at_k_mean", "id_recovery_mean",
         "mota_mean", "hota_mean"}


def plot_curves(sweep_dir, rows, curve_axis, others):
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
    return save_fig(fig, os.path.join(sweep_dir, "sweep_curves.png"))


def sweep_report(sweep_dir):
    rows = read_csv(os.path.join(sweep_dir, "sweep_curve.csv"))
    if not rows:
        raise SystemExit(f"report.py: {sweep_dir}/sweep_curve.csv is missing or empty")
    study = read_json(os.path.join(sweep_dir, "study.json"), required=False)
    axes = [k for k in rows[0].keys() if k not in FIXED]
    curve_axis = study.get("curve_axis") or ("gap_length" if "gap_length" in axes else axes[0]
                                             if axes else "")
    others = [a for a in axes if a != curve_axis]
    body = [f"<h1>slammot sweep: {esc(study.get('name', sweep_dir))}</h1>",
            f"<p>scenario {esc(study.get('scenario', '?'))}; curve axis "
            f"<b>{esc(curve_axis)}</b>; seeds averaged.</p>"]
    if HAVE_MPL and curve_axis:
        body.append(figure("ID recovery and IDSW vs " + curve_axis,
                           plot_curves(sweep_dir, rows, curve_axis, others)))
    elif not HAVE_MPL:
        body.append(no_mpl_warning("sweep report"))
    head = axes + ["method", "runs", "IDSW", "IDSW sd", "IDrec@k", "IDrec", "MOTA", "HOTA"]
    trs = [[esc(r[a]) for a in axes] + [
        esc(r["method"]), esc(r["runs"]), cell(fnum(r["idsw_mean"]), "{:.1f}"),
        cell(fnum(r["idsw_std"]), "{:.1f}"), cell(fnum(r["id_recovery_at_k_mean"]), "{:.3f}"),
        cell(fnum(r["id_recovery_mean"]), "{:.3f}"), cell(fnum(r["mota_mean"]), "{:.4f}"),
        cell(fnum(r["hota_mean"]), "{:.4f}")] for r in rows]
    body += ["<h2>Table</h2>", table(head, trs),
             "<p><a href='sweep_curve.csv'>sweep_curve.csv</a> "
             "<a href='sweep_runs.csv'>sweep_runs.csv</a></p>"]
    write_atomic(os.path.join(sweep_dir, "sweep_report.html"),
                 page("slammot sweep report", "\n".join(body)))
