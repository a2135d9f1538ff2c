"""The fidelity rows: each a statistic of the record tables of records.py (the same function on
both sides). A row reads one table; its value is NaN when the table has too few records."""

import numpy as np

from fidelity import ghosts as gh

RANGE_BINS = ((0, 15), (15, 30), (30, 45), (45, 90))
POINT_BINS = ((1, 9), (10, 49), (50, 199), (200, None))
MIN_RECORDS = 5  # fewer records in a row's selection: no value (NaN), "no data"
# Fewer bootstrap units (sequences or blocks) holding a row's records on a side: "too few", not
# judged. The bootstrap measures the spread between units, and records from one unit have none
# (standard error 0 by construction, whatever the value's real uncertainty).
MIN_UNITS = 2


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


def _interior_hit_rate(span, hits):
    if (span >= 3).sum() < MIN_RECORDS:
        return float("nan")
    return gh.hit_rate(span, hits)


def _all(t, table):
    return np.ones(len(t[table]["unit"]), bool)


def _gt_mask(t, sel=None):
    g = t["gt"]
    keep = ~g["points_only"].astype(bool)
    return keep & sel(g) if sel else keep


def _points_mask(t, lo, hi):
    n = t["gt"]["points"]
    return (n >= lo) & (n <= (hi if hi is not None else np.inf))


def _range_mask(t, lo, hi):
    r = t["pair"]["range"]
    return (r >= lo) & (r < hi)


def _flag_mask(t, table, where):
    return t[table][where] > 0


def _row(key, label, table, stat, cols, mask=None):
    """A row: stat over the columns `cols` of `table`, restricted to `mask(t)` (default: all its
    records). The mask also names the records, and so the bootstrap units, the value rests on."""
    mask = mask or (lambda t: _all(t, table))

    def value(t):
        m = mask(t)
        return stat(*(t[table][c][m] for c in cols))

    return key, label, table, value, mask


def _rows():
    rows = [_row("recall", "recall (all ground truth in view)", "gt", _mean, ["hit"], _gt_mask)]
    for lo, hi in RANGE_BINS:
        rows.append(_row(f"recall_range_{lo}_{hi}", f"recall, range {lo}-{hi} m", "gt", _mean, ["hit"],
                         lambda t, lo=lo, hi=hi: _gt_mask(t, lambda g: (g["range"] >= lo) & (g["range"] < hi))))
    for occ in (0, 1, 2):
        rows.append(_row(f"recall_occluded_{occ}", f"recall, occluded {occ}", "gt", _mean, ["hit"],
                         lambda t, occ=occ: _gt_mask(t, lambda g: g["occluded"] == occ)))
    for lo, hi in POINT_BINS:
        name = f"{lo}-{hi}" if hi else f">={lo}"
        rows.append(_row(f"recall_points_{lo}_{hi or 'inf'}", f"recall, {name} points in box (frames with scans)",
                         "gt", _mean, ["hit"], lambda t, lo=lo, hi=hi: _points_mask(t, lo, hi)))
    rows += [
        _row("fp_per_frame", "false positives per frame", "frame", _mean, ["fp"]),
        _row("fp_next_frame_recurrence", "FP next-frame recurrence", "fp", _mean, ["recur"]),
    ]
    # Where the false positives lie: a near one stays in view and in scope for its whole life.
    for q in (0.25, 0.5, 0.75):
        rows.append(_row(f"fp_range_p{int(q * 100)}", f"FP range p{int(q * 100)} (m)", "fp_range",
                         lambda v, q=q: _quantile(v, q), ["range"]))
    for q in (0.5, 0.75, 0.95, 0.99):
        rows.append(_row(f"fp_chain_length_p{int(q * 100)}", f"FP chain length p{int(q * 100)} (frames)", "chain",
                         lambda v, q=q: _quantile(v, q), ["length"]))
    rows.append(_row("fp_chain_length_mean", "FP chain length mean (frames)", "chain", _mean, ["length"]))
    # Ghosts joined over missed frames: how long a flickering ghost lasts and how often it skips.
    for q in (0.5, 0.9):
        rows.append(_row(f"fp_ghost_span_p{int(q * 100)}", f"FP ghost span p{int(q * 100)} (frames, >= 2 boxes)",
                         "ghost", lambda v, q=q: _quantile(v, q), ["span"]))
    rows += [
        _row("fp_ghost_singles_per_frame", "FP single-box ghosts per frame", "ghost_frame", _mean, ["singles"]),
        _row("fp_ghost_births_per_frame", "FP ghosts of >= 2 boxes born per frame", "ghost_frame", _mean, ["births"]),
        _row("fp_ghost_span_mean", "FP ghost span mean (frames, >= 2 boxes)", "ghost", _mean, ["span"]),
        _row("fp_ghost_hit_rate", "FP ghost hit rate inside the span", "ghost", _interior_hit_rate, ["span", "hits"]),
        _row("fp_ghost_long_per_1000", f"FP ghosts of >= {gh.LONG_BOXES} boxes per 1000 frames", "ghost_frame",
             lambda v: 1000.0 * _mean(v), ["long_births"]),
        _row("fp_ghost_long_boxes_per_frame", f"FP boxes per frame in ghosts of >= {gh.LONG_BOXES} boxes",
             "ghost_frame", _mean, ["long_boxes"]),
        _row("fp_ghost_score_p50", "FP ghost mean score p50 (raw, >= 2 boxes)", "ghost",
             lambda v: _quantile(v, 0.5), ["score"]),
        _row("fp_ghost_long_score_p50", f"FP ghost mean score p50 (raw, >= {gh.LONG_BOXES} boxes)", "ghost",
             lambda v: _quantile(v, 0.5), ["score"], lambda t: t["ghost"]["hits"] >= gh.LONG_BOXES),
        _row("fp_ghost_gap_share", "FP ghost links over a missed frame (share)", "ghost_link",
             lambda g: _mean(g > 0), ["gap"]),
    ]
    for who, flag in (("TP", "tp"), ("FP", "fp")):
        for q in (0.05, 0.5, 0.95):
            rows.append(_row(f"{flag}_score_p{int(q * 100):02d}", f"{who} score p{int(q * 100):02d} (raw)", "det",
                             lambda v, q=q: _quantile(v, q), ["score"], lambda t, flag=flag: _flag_mask(t, "det", flag)))
    rows += [
        _row("spearman_score_iou", "Spearman(score, 3D IoU), matched", "pair", spearman, ["score", "iou"]),
        _row("iou_median", "3D IoU median, matched", "pair", lambda v: _quantile(v, 0.5), ["iou"]),
    ]
    for axis in ("along", "across"):
        for lo, hi in RANGE_BINS:
            rows.append(_row(f"sigma_{axis}_{lo}_{hi}", f"centre sigma {axis} the ray, {lo}-{hi} m (m)", "pair",
                             robust_sigma, [axis], lambda t, lo=lo, hi=hi: _range_mask(t, lo, hi)))
    for col, name in (("dl", "length"), ("dw", "width"), ("dh", "height")):
        rows.append(_row(f"sigma_{name}", f"{name} error sigma (m)", "pair", robust_sigma, [col]))
    rows += [
        _row("sigma_yaw", "yaw error sigma, flips folded (rad)", "pair", robust_sigma, ["yaw"]),
        _row("yaw_flip_rate", "yaw flip rate (error beyond 90 deg)", "pair", _mean, ["flip"]),
    ]
    for col, name in (("along", "along-ray"), ("across", "across-ray"), ("yaw", "yaw")):
        rows.append(_row(f"lag1_{col}", f"lag-1 autocorrelation, {name} error", "lag", pearson,
                         [col + "0", col + "1"]))
    return rows


def units_of(t, row):
    """How many bootstrap units the row's records come from."""
    _, _, table, _, mask = row
    return len(set(t[table]["unit"][mask(t)].tolist()))


ROWS = _rows()  # (key, label, table, value, mask)
