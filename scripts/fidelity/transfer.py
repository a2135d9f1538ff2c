"""Transfer check (issue 20, item 5): per class and metric, rank the four trackers on the bench
suite (the mean over scenarios of `slammot run` results.json, as the issue defines it) and on a
`slammot kitti` replay (results.json), and give Kendall's tau-b between the two rankings. The
devkit pools its sequences, so when every run has `clear_counts` the suite is also pooled the same
way and its tau reported beside (MOTA = 1 - sum(fn + fp + idsw) / sum(num_gt), HOTA the mean
weighted by each run's scored GT boxes); the verdict stays on the mean."""

import json
import math
import pathlib

from fidelity.kitti_root import InputError

TRACKERS = ("conf", "conf-pred", "fg3dmot", "ab3dmot")
METRICS = ("hota", "mota")
CLASSES = ("car", "pedestrian", "cyclist")
GOAL = 2.0 / 3.0


def _load(path):
    path = pathlib.Path(path)
    if path.is_dir():
        path = path / "results.json"
    try:
        return path, json.loads(path.read_text())
    except (OSError, ValueError) as e:
        raise InputError(f"{path}: {e}") from None


def _finite(v):
    return isinstance(v, (int, float)) and math.isfinite(v)


def sim_value(method, cls, metric):
    """Per-class figure (`methods[].classes.<cls>`); a run without per-class figures simulated cars
    only, so its all-class figure is the car figure."""
    if "classes" in method:
        v = method["classes"].get(cls, {}).get(metric)
    else:
        v = method.get(metric) if cls == "car" else None
    return v if _finite(v) else None


def sim_counts(method, cls, path):
    """(num_gt, fp, fn, idsw) of the class (the all-class entry for a run without classes)."""
    entry = method.get("classes", {}).get(cls) if "classes" in method else (method if cls == "car" else None)
    c = (entry or {}).get("clear_counts")
    if not c:
        return None
    bad = [k for k in ("num_gt", "fp", "fn") if not isinstance(c.get(k), int) or c[k] < 0]
    if bad:
        raise InputError(f"{path}: {method.get('method')} {cls} clear_counts: '{bad[0]}' is not a count")
    return (c["num_gt"], c["fp"], c["fn"], entry.get("idsw", 0)) if c["num_gt"] else None


def _suite_values(sims, cls, metric):
    """Per tracker, the suite's mean over the runs with the class, and the pooled figure when
    every such run has its counts (else None); and how many runs were used."""
    per_run = [[sim_value(ms[t], cls, metric) for t in TRACKERS] for _, ms in sims]
    counts = [[sim_counts(ms[t], cls, p) for t in TRACKERS] for p, ms in sims]
    used = [(v, c) for v, c in zip(per_run, counts) if all(x is not None for x in v)]
    if not used:
        return [], None, 0
    mean = [sum(v[i] for v, _ in used) / len(used) for i in range(len(TRACKERS))]
    if not all(all(x is not None for x in c) for _, c in used):
        return mean, None, len(used)
    pooled = []
    for i in range(len(TRACKERS)):
        gt = sum(c[i][0] for _, c in used)
        if metric == "mota":
            pooled.append(1.0 - sum(c[i][1] + c[i][2] + c[i][3] for _, c in used) / gt)
        else:
            pooled.append(sum(v[i] * c[i][0] for v, c in used) / gt)
    return mean, pooled, len(used)


def kitti_value(method, cls, metric):
    evals = [e for e in method.get("evaluations", []) if str(e.get("class", "")).lower() == cls
             and e.get("has_ground_truth", True)]
    if not evals:
        return None
    e = min(evals, key=lambda e: e.get("iou_threshold", 1.0))  # the first (0.25) threshold
    v = e.get("combined", {}).get(metric)
    return v if _finite(v) else None


def kendall_tau_b(a, b):
    n = len(a)
    conc = disc = ta = tb = 0
    for i in range(n):
        for j in range(i + 1, n):
            da, db = a[i] - a[j], b[i] - b[j]
            if da == 0 and db == 0:
                continue
            if da == 0:
                ta += 1
            elif db == 0:
                tb += 1
            elif da * db > 0:
                conc += 1
            else:
                disc += 1
    denom = math.sqrt((conc + disc + ta) * (conc + disc + tb))
    return (conc - disc) / denom if denom else float("nan")


def _methods(doc, path):
    ms = {m.get("method"): m for m in doc.get("methods", [])}
    missing = [t for t in TRACKERS if t not in ms]
    if missing:
        raise InputError(f"{path}: methods[] lacks {', '.join(missing)} (run with --method all)")
    return ms


def _run_tracker_yaml(results_path):
    """The tracker block a suite run ran with (its run_config.json), or None when not recorded;
    a run_config.json that is there but unreadable is an error, not a silent pass."""
    cfg = results_path.parent / "run_config.json"
    if not cfg.is_file():
        return None
    try:
        y = json.loads(cfg.read_text()).get("tracker_yaml")
    except (OSError, ValueError, AttributeError) as e:
        raise InputError(f"{cfg}: {e}") from None
    if y is not None and not isinstance(y, str):
        raise InputError(f"{cfg}: tracker_yaml is not a string")
    return y


def tracker_mismatches(sim_paths, kdoc):
    """Suite runs whose tracker block differs from the replay's. A tracker block applies to every
    method, so such a run compares the trackers under other settings than KITTI's (before
    session 12 the road configuration gave every baseline conf's report rule this way)."""
    kitti_yaml = (kdoc.get("tracker_yaml") or "").strip()
    out = []
    for p in sim_paths:
        y = _run_tracker_yaml(p)
        if y is not None and y.strip() != kitti_yaml:
            out.append({"run": str(p), "tracker_yaml": y.strip(), "kitti_tracker_yaml": kitti_yaml})
    return out


def _one_line(yaml_text):
    return "; ".join(line.strip() for line in yaml_text.splitlines() if line.strip()) or "(none)"


def transfer(sim_paths, kitti_path):
    sims = [(p, _methods(d, p)) for p, d in (_load(s) for s in sim_paths)]
    kp, kdoc = _load(kitti_path)
    kitti = _methods(kdoc, kp)
    out = {"suite": [str(p) for p, _ in sims], "kitti": str(kp), "trackers": list(TRACKERS),
           "goal": GOAL, "tracker_mismatch": tracker_mismatches([p for p, _ in sims], kdoc),
           "entries": []}
    for cls in CLASSES:
        for metric in METRICS:
            mean, pooled, n_used = _suite_values(sims, cls, metric)
            real = [kitti_value(kitti[t], cls, metric) for t in TRACKERS]
            e = {"class": cls, "metric": metric, "scenarios_used": n_used}
            if not mean or any(x is None for x in real):
                e.update({"tau": None, "verdict": "no data"})
            else:
                tau = kendall_tau_b(mean, real)
                e.update({"suite_mean": dict(zip(TRACKERS, mean)), "kitti": dict(zip(TRACKERS, real)),
                          "suite_rank": _rank(mean), "kitti_rank": _rank(real), "tau": tau,
                          "verdict": "pass" if tau >= GOAL - 1e-9 else "fail"})
                if pooled is not None:
                    e.update({"suite_pooled": dict(zip(TRACKERS, pooled)),
                              "suite_pooled_rank": _rank(pooled), "tau_pooled": kendall_tau_b(pooled, real)})
            out["entries"].append(e)
    return out


def _rank(values):
    order = sorted(range(len(values)), key=lambda i: -values[i])
    return [TRACKERS[i] for i in order]


def table_text(doc):
    out = [f"Kendall tau-b between tracker rankings, bench suite ({len(doc['suite'])} runs, mean) vs "
           f"{doc['kitti']}; goal tau >= 2/3; tau pooled: the suite pooled as the devkit pools sequences", "",
           "| class | metric | suite ranking (mean) | KITTI ranking | tau | verdict | tau pooled |",
           "|---|---|---|---|---|---|---|"]
    for e in doc["entries"]:
        if e["tau"] is None:
            out.append(f"| {e['class']} | {e['metric']} | - | - | - | no data | - |")
            continue
        s = " > ".join(f"{t} {e['suite_mean'][t]:.3f}" for t in e["suite_rank"])
        k = " > ".join(f"{t} {e['kitti'][t]:.3f}" for t in e["kitti_rank"])
        tp = f"{e['tau_pooled']:.3f}" if e.get("tau_pooled") is not None else "-"
        out.append(f"| {e['class']} | {e['metric']} | {s} | {k} | {e['tau']:.3f} | {e['verdict']} | {tp} |")
    bad = doc.get("tracker_mismatch") or []
    if bad:
        out += ["", f"warning: {len(bad)} of {len(doc['suite'])} suite runs ran with tracker settings the KITTI "
                f"replay did not use (replay: {_one_line(bad[0]['kitti_tracker_yaml'])}; first run {bad[0]['run']}: "
                f"{_one_line(bad[0]['tracker_yaml'])}). "
                "A tracker block applies to every method, so these rankings compare the trackers under other "
                "settings (scripts/transfer-check runs the suite with --tracker-defaults)."]
    return "\n".join(out) + "\n"
