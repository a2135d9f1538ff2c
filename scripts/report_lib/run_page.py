"""report.html of a `slammot run` folder: scenario, configuration, metrics, plots, data."""

import os
import re

from .common import (HAVE_MPL, by_method, cell, coincide_note, data_links, esc, figure,
                     key_values, no_mpl_warning, page, read_csv, read_json, same_rows, section, table,
                     write_atomic)
from . import object_errors
from . import run_plots

CONFIG_KEYS = ["scenario_file", "frames", "methods", "ego", "dynamic_point_removal", "gap_length",
               "sets", "detector_overrides", "detector_yaml", "evaluation_yaml", "tracker_yaml",
               "odometry_yaml", "joint_yaml", "static_map"]


def scenario_description(config):
    """run_config.json's description; for folders older than that key, the scenario file's."""
    if config.get("scenario_description"):
        return config["scenario_description"]
    path = config.get("scenario_file", "")
    if path and os.path.exists(path):
        with open(path, encoding="utf-8") as f:
            m = re.search(r"^description:\s*(.+)$", f.read(), re.M)
            if m:
                return m.group(1).strip()
    return ""


def metrics_table(results):
    head = ["method", "MOTA", "MOTP", "HOTA", "DetA", "AssA", "IDSW", "FRAG", "recall",
            "precision", "ATE RMSE [m]", "ATE mean [m]", "odometry", "association", "solve",
            "core", "sim"]
    rows = []
    for m in results.get("methods", []):
        t = m.get("timing_ms", {})
        rows.append([esc(m["method"]), cell(m.get("mota"), "{:.4f}"),
                     cell(m.get("motp"), "{:.4f}"), cell(m.get("hota"), "{:.4f}"),
                     cell(m.get("deta"), "{:.4f}"), cell(m.get("assa"), "{:.4f}"),
                     cell(m.get("idsw"), "{}"), cell(m.get("frag"), "{}"),
                     cell(m.get("recall"), "{:.4f}"), cell(m.get("precision"), "{:.4f}"),
                     cell(m.get("ate_rmse"), "{:.3f}"), cell(m.get("ate_mean"), "{:.3f}")] +
                    [cell(t.get(k), "{:.2f}") for k in
                     ("odometry_ms", "association_ms", "solve_ms", "core_ms", "sim_ms")])
    return (table(head, rows) + "<p class='note'>Times in ms per frame. ATE unaligned from the "
            "known start.</p>")


def class_table(results):
    """Per KITTI evaluation class (results.json methods[].classes), the classes with figures."""
    rows = []
    for m in results.get("methods", []):
        for name, c in sorted(m.get("classes", {}).items()):
            if c.get("mota") is None:
                continue
            rows.append([esc(m["method"]), esc(name), cell(c.get("mota"), "{:.4f}"),
                         cell(c.get("hota"), "{:.4f}"), cell(c.get("idsw"), "{}"),
                         cell(c.get("recall"), "{:.4f}"), cell(c.get("precision"), "{:.4f}")])
    if not rows:
        return ""
    head = ["method", "class", "MOTA", "HOTA", "IDSW", "recall", "precision"]
    return (table(head, rows) + "<p class='note'>KITTI evaluation classes: van, truck and bus "
            "count as car.</p>")


def recovery_table(results):
    ks = sorted({int(k) for m in results.get("methods", []) for k in m.get("id_recovery", {})})
    if not ks:
        return "<p>No detection gaps in this run.</p>"
    rows = [[esc(m["method"])] + [cell(m.get("id_recovery", {}).get(str(k)), "{:.2f}")
                                  for k in ks] for m in results.get("methods", [])]
    return table(["method"] + [f"k={k}" for k in ks], rows)


def header(results, config, methods):
    desc = scenario_description(config)
    facts = [("scenario", results.get("scenario")), ("description", desc),
             ("seed", results.get("seed")), ("version", config.get("version", "")),
             ("methods", ", ".join(methods))]
    return (f"<h1>slammot run: {esc(results.get('scenario'))}</h1>\n" +
            (f"<p class='desc'>{esc(desc)}</p>\n" if desc else "") +
            section("run", "Run", key_values(facts)))


def plots(run_dir, methods, gt):
    ego = read_csv(os.path.join(run_dir, "ego_error.csv"))
    timeline = by_method(read_csv(os.path.join(run_dir, "id_timeline.csv")))
    frames = by_method(read_csv(os.path.join(run_dir, "object_error_frames.csv")))
    out = [figure("Bird's-eye view", run_plots.plot_bev(
        run_dir, methods, ego, read_csv(os.path.join(run_dir, "tracks.csv")), gt))]
    rec, twins = run_plots.plot_recovery(run_dir, methods,
                                         read_csv(os.path.join(run_dir, "id_recovery.csv")))
    out.append(figure("ID recovery vs gap length", rec, coincide_note(twins)))
    same = same_rows(timeline, methods, ("frame", "gt_id", "track_id"))
    out += [figure(f"ID timeline: {m}", run_plots.plot_timeline(run_dir, m, timeline.get(m, [])),
                   f"Identical to {same[m]}'s timeline." if m in same else "")
            for m in methods]
    same = same_rows(frames, methods, ("frame", "gt_id", "longitudinal_err_m", "lateral_err_m",
                                       "yaw_err_rad"))
    out += [figure(f"Per-object errors: {m}",
                   object_errors.plot_object_errors(run_dir, m, frames.get(m, [])),
                   f"Identical to {same[m]}'s errors." if m in same else "")
            for m in methods]
    ego_png, twins = run_plots.plot_ego_error(run_dir, methods, ego)
    out.append(figure("Ego error over time", ego_png, coincide_note(twins)))
    out.append(figure("Time per frame", run_plots.plot_timing(
        run_dir, methods, read_csv(os.path.join(run_dir, "timing.csv")))))
    return "\n".join(f for f in out if f)


def run_report(run_dir):
    results = read_json(os.path.join(run_dir, "results.json"))
    config = read_json(os.path.join(run_dir, "run_config.json"), required=False)
    methods = [m["method"] for m in results.get("methods", [])]
    gt = read_csv(os.path.join(run_dir, "gt_objects.csv"))
    body = [header(results, config, methods),
            section("metrics", "Metrics", metrics_table(results)),
            section("classes", "Metrics per class", class_table(results))
            if class_table(results) else "",
            section("id-recovery", "ID recovery rate per gap length", recovery_table(results)),
            section("plots", "Plots", plots(run_dir, methods, gt)) if HAVE_MPL
            else no_mpl_warning("run report"),
            section("object-errors", "Per-object errors (RMSE)", object_errors.object_table(
                methods, read_csv(os.path.join(run_dir, "object_errors.csv")), gt)),
            section("configuration", "Configuration (resolved)",
                    key_values([(k, config.get(k)) for k in CONFIG_KEYS]) if config else
                    "<p>run_config.json not found.</p>"),
            section("data", "Data", data_links(run_dir, ["results.json", "run_config.json"]))]
    write_atomic(os.path.join(run_dir, "report.html"), page("slammot run report", "\n".join(body)))
