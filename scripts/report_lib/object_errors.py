"""Per-object errors of a run: long/lat/yaw of each GT object against its majority track over
time (object_error_frames.csv) and the RMSE table (object_errors.csv, paper Table 4). A heading
off by pi shows here and nowhere in MOTA or HOTA."""

import math
import os

from .common import by_method, cell, esc, fnum, plt, save_fig, table

PANELS = [("longitudinal_err_m", "longitudinal [m]"), ("lateral_err_m", "lateral [m]"),
          ("yaw_err_rad", "yaw [rad]")]
YAW_FLAG_RAD = 0.5  # a yaw RMSE above this is a heading error, not noise


def object_series(rows, col):
    """gt_id -> (times, values), NaN inserted where frames are missing so lines break there."""
    out = {}
    for r in sorted(rows, key=lambda r: (int(r["gt_id"]), int(r["frame"]))):
        ts, vs, last = out.setdefault(r["gt_id"], ([], [], [None]))
        f = int(r["frame"])
        v = fnum(r[col])
        # A gap in frames, or a wrapped yaw jumping between +pi and -pi: no line across it.
        if last[0] is not None and (f != last[0] + 1 or (col == "yaw_err_rad" and vs
                                                         and abs(v - vs[-1]) > math.pi)):
            ts.append(math.nan)
            vs.append(math.nan)
        ts.append(fnum(r["stamp_s"]))
        vs.append(v)
        last[0] = f
    return {g: (ts, vs) for g, (ts, vs, _) in out.items()}


def plot_object_errors(run_dir, method, rows):
    if not rows:
        return None
    fig, axes = plt.subplots(3, 1, figsize=(12, 7.5), sharex=True)
    for ax, (col, label) in zip(axes, PANELS):
        for g, (ts, vs) in object_series(rows, col).items():
            # tab10 colours, a new dash pattern every ten ids: neighbouring ids stay apart.
            ax.plot(ts, vs, lw=1.2, color=f"C{int(g) % 10}", label=f"gt {g}",
                    linestyle=["-", "--", ":"][(int(g) // 10) % 3])
        ax.axhline(0.0, color="k", lw=0.6)
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
    yaw_max = max((abs(fnum(r["yaw_err_rad"])) for r in rows), default=0.0)
    if yaw_max > 1.0:  # a heading error: the whole circle, in multiples of pi/2
        axes[2].set_ylim(-math.pi - 0.2, math.pi + 0.2)
        axes[2].set_yticks([-math.pi, -math.pi / 2, 0, math.pi / 2, math.pi])
        axes[2].set_yticklabels(["-pi", "-pi/2", "0", "pi/2", "pi"])
    else:
        axes[2].set_ylim(-max(0.1, 1.1 * yaw_max), max(0.1, 1.1 * yaw_max))
    axes[2].set_xlabel("time [s]")
    n = len(axes[0].get_lines()) - 1
    axes[0].legend(loc="upper left", bbox_to_anchor=(1.01, 1.0), fontsize=7, ncol=1 + n // 20)
    axes[0].set_title(f"{method}: each GT object's error against its majority track "
                      "(object heading frame; colour = GT id)")
    return save_fig(fig, os.path.join(run_dir, f"object_errors_{method}.png"))


def object_table(methods, errors, gt_rows):
    """Rows: GT objects, longest ground truth first; per method the RMSEs; yaw RMSEs above
    YAW_FLAG_RAD in bold red."""
    cls = {r["gt_id"]: r["class"] for r in gt_rows}
    em = {m: {r["gt_id"]: r for r in rs} for m, rs in by_method(errors).items()}
    frames = {r["gt_id"]: int(r["gt_frames"]) for r in errors}
    ids = sorted(frames, key=lambda g: (-frames[g], int(g)))  # longest first, as in Table 4
    head = ["gt id", "class", "frames"] + [f"{m} {k}" for m in methods
                                           for k in ("long [m]", "lat [m]", "yaw [rad]")]
    rows = []
    for g in ids:
        first = next((em[m][g] for m in methods if g in em.get(m, {})), {})
        row = [esc(g), esc(cls.get(g, "?")), esc(first.get("gt_frames", "-"))]
        for m in methods:
            r = em.get(m, {}).get(g)
            if r is None or r["tracked_frames"] == "0":
                row += ["-", "-", "-"]
                continue
            yaw = fnum(r["yaw_rmse_rad"])
            yaw_txt = cell(yaw, "{:.2f}")
            if yaw > YAW_FLAG_RAD:
                yaw_txt = f"<b class='bad'>{yaw_txt}</b>"
            row += [cell(fnum(r["longitudinal_rmse_m"]), "{:.2f}"),
                    cell(fnum(r["lateral_rmse_m"]), "{:.2f}"), yaw_txt]
        rows.append(row)
    return (table(head, rows) + f"<p class='note'>RMSE over the frames each object is matched to "
            f"its majority track; yaw above {YAW_FLAG_RAD} rad in bold.</p>")
