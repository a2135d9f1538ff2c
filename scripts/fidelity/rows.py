"""The fidelity rows: each a statistic of the record tables of records.py (the same function on
both sides). A row reads one table; its value is NaN when the table has too few records."""

import numpy as np

RANGE_BINS = ((0, 15), (15, 30), (30, 45), (45, 90))
POINT_BINS = ((1, 9), (10, 49), (50, 199), (200, None))
MIN_RECORDS = 5  # fewer records in a row's selection: no value (NaN), "no data"


def _mean(values):
    return float(np.mean(values)) if len(values) >= MIN_RECORDS else float("nan")


def _quantile(values, q):
    return float(np.quantile(values, q)) if len(values) >= MIN_RECORDS else float("nan")


def robust_sigma(values):
    """1.4826 x median absolute deviation: a few wrong matches within the radius do not set it."""
    if len(values) < MIN_RECORDS:
        return float("nan")
    return float(1.4826 * np.median(np.abs(values - np.median(values))))


def _ranks(v):
    order = np.argsort(v, kind="stable")
    r = np.empty(len(v))
    r[order] = np.arange(len(v))
    # ties share their mean rank
    _, inv, counts = np.unique(v, return_inverse=True, return_counts=True)
    sums = np.bincount(inv, weights=r)
    return sums[inv] / counts[inv]


def spearman(a, b):
    if len(a) < MIN_RECORDS:
        return float("nan")
    ra, rb = _ranks(a), _ranks(b)
    if ra.std() == 0 or rb.std() == 0:
        return float("nan")
    return float(np.corrcoef(ra, rb)[0, 1])


def pearson(a, b):
    if len(a) < MIN_RECORDS or np.std(a) == 0 or np.std(b) == 0:
        return float("nan")
    return float(np.corrcoef(a, b)[0, 1])


def _gt(t, sel=None):
    g = t["gt"]
    keep = ~g["points_only"].astype(bool)
    return g["hit"][keep & sel(g)] if sel else g["hit"][keep]


def _points(t, lo, hi):
    g = t["gt"]
    n = g["points"]
    sel = (n >= lo) & (n <= (hi if hi is not None else np.inf))
    return g["hit"][sel]


def _pair_range(t, col, lo, hi):
    p = t["pair"]
    sel = (p["range"] >= lo) & (p["range"] < hi)
    return p[col][sel]


def _col(t, table, col, where=None):
    d = t[table]
    return d[col][d[where] > 0] if where else d[col]


def _rows():
    rows = [("recall", "recall (all ground truth in view)", "gt", lambda t: _mean(_gt(t)))]
    for lo, hi in RANGE_BINS:
        rows.append((f"recall_range_{lo}_{hi}", f"recall, range {lo}-{hi} m", "gt",
                     lambda t, lo=lo, hi=hi: _mean(_gt(t, lambda g: (g["range"] >= lo) & (g["range"] < hi)))))
    for occ in (0, 1, 2):
        rows.append((f"recall_occluded_{occ}", f"recall, occluded {occ}", "gt",
                     lambda t, occ=occ: _mean(_gt(t, lambda g: g["occluded"] == occ))))
    for lo, hi in POINT_BINS:
        name = f"{lo}-{hi}" if hi else f">={lo}"
        rows.append((f"recall_points_{lo}_{hi or 'inf'}", f"recall, {name} points in box (frames with scans)",
                     "gt", lambda t, lo=lo, hi=hi: _mean(_points(t, lo, hi))))
    rows += [
        ("fp_per_frame", "false positives per frame", "frame", lambda t: _mean(_col(t, "frame", "fp"))),
        ("fp_next_frame_recurrence", "FP next-frame recurrence", "fp", lambda t: _mean(_col(t, "fp", "recur"))),
    ]
    # Where the false positives lie: a near one stays in view and in scope for its whole life.
    for q in (0.25, 0.5, 0.75):
        rows.append((f"fp_range_p{int(q * 100)}", f"FP range p{int(q * 100)} (m)", "fp_range",
                     lambda t, q=q: _quantile(_col(t, "fp_range", "range"), q)))
    for q in (0.5, 0.75, 0.95, 0.99):
        rows.append((f"fp_chain_length_p{int(q * 100)}", f"FP chain length p{int(q * 100)} (frames)", "chain",
                     lambda t, q=q: _quantile(_col(t, "chain", "length"), q)))
    rows.append(("fp_chain_length_mean", "FP chain length mean (frames)", "chain",
                 lambda t: _mean(_col(t, "chain", "length"))))
    for who, flag in (("TP", "tp"), ("FP", "fp")):
        for q in (0.05, 0.5, 0.95):
            rows.append((f"{flag}_score_p{int(q * 100):02d}", f"{who} score p{int(q * 100):02d} (raw)", "det",
                         lambda t, q=q, flag=flag: _quantile(_col(t, "det", "score", flag), q)))
    rows += [
        ("spearman_score_iou", "Spearman(score, 3D IoU), matched", "pair",
         lambda t: spearman(_col(t, "pair", "score"), _col(t, "pair", "iou"))),
        ("iou_median", "3D IoU median, matched", "pair", lambda t: _quantile(_col(t, "pair", "iou"), 0.5)),
    ]
    for axis in ("along", "across"):
        for lo, hi in RANGE_BINS:
            rows.append((f"sigma_{axis}_{lo}_{hi}", f"centre sigma {axis} the ray, {lo}-{hi} m (m)", "pair",
                         lambda t, axis=axis, lo=lo, hi=hi: robust_sigma(_pair_range(t, axis, lo, hi))))
    for col, name in (("dl", "length"), ("dw", "width"), ("dh", "height")):
        rows.append((f"sigma_{name}", f"{name} error sigma (m)", "pair",
                     lambda t, col=col: robust_sigma(_col(t, "pair", col))))
    rows += [
        ("sigma_yaw", "yaw error sigma, flips folded (rad)", "pair", lambda t: robust_sigma(_col(t, "pair", "yaw"))),
        ("yaw_flip_rate", "yaw flip rate (error beyond 90 deg)", "pair", lambda t: _mean(_col(t, "pair", "flip"))),
    ]
    for col, name in (("along", "along-ray"), ("across", "across-ray"), ("yaw", "yaw")):
        rows.append((f"lag1_{col}", f"lag-1 autocorrelation, {name} error", "lag",
                     lambda t, col=col: pearson(_col(t, "lag", col + "0"), _col(t, "lag", col + "1"))))
    return rows


ROWS = _rows()  # (key, label, table, statistic)
