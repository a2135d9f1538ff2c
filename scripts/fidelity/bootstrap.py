"""Sampling uncertainty of every row on each side, by a bootstrap over that side's units
(sequences, or 50-frame blocks where a side has fewer than 8 sequences), and the tolerance rule:
a row passes when |emulator - real| <= z * sqrt(se_emulator^2 + se_real^2), z the two-sided normal
quantile at a family-wise 5 % over the class's rows with data (Bonferroni). docs/fidelity.md."""

import statistics

import numpy as np

REPLICATES = 200
SEED = 20  # issue 20: a fixed generator, so the tolerances and verdicts are deterministic
FAMILY_ALPHA = 0.05


class Resampler:
    """Draws bootstrap replicates of a side's tables: units with replacement, each drawn unit
    bringing all its records in every table."""

    def __init__(self, tables):
        self.tables = tables
        units = sorted({str(u) for tab in tables.values() for u in tab.get("unit", [])})
        self.units = units
        self.index = {}
        for name, tab in tables.items():
            u = np.array([str(x) for x in tab.get("unit", [])], dtype=str)
            self.index[name] = {k: np.flatnonzero(u == k) for k in units}

    def replicate(self, rng):
        draw = rng.integers(0, len(self.units), len(self.units))
        out = {}
        for name, tab in self.tables.items():
            parts = [self.index[name][self.units[i]] for i in draw]
            idx = np.concatenate(parts) if parts else np.zeros(0, int)
            out[name] = {c: v[idx] for c, v in tab.items()}
        return out


def standard_errors(tables, rows, replicates=REPLICATES, seed=SEED):
    """{row key: bootstrap standard error} (NaN where fewer than 10 replicates have a value)."""
    if not any(len(t.get("unit", [])) for t in tables.values()):
        return {key: float("nan") for key, *_ in rows}
    rs, rng = Resampler(tables), np.random.default_rng(seed)
    draws = {key: [] for key, *_ in rows}
    for _ in range(replicates):
        rep = rs.replicate(rng)
        for key, _, _, fn, _ in rows:
            v = fn(rep)
            if np.isfinite(v):
                draws[key].append(v)
    return {k: float(np.std(v, ddof=1)) if len(v) >= 10 else float("nan") for k, v in draws.items()}


def z_for(rows_with_data):
    m = max(rows_with_data, 1)
    return statistics.NormalDist().inv_cdf(1.0 - FAMILY_ALPHA / (2.0 * m))


def verdicts(values_real, se_real, values_emu, se_emu, too_few=frozenset()):
    """{key: (tolerance, verdict)} with verdict pass | fail | no data | too few (a value on both
    sides, but from fewer than rows.MIN_UNITS bootstrap units on one: not judged, not counted in z)."""
    keys = list(values_real)
    has = {k for k in keys if all(np.isfinite(x[k]) for x in (values_real, values_emu, se_real, se_emu))}
    ok = [k for k in keys if k in has and k not in too_few]
    z = z_for(len(ok))
    out = {}
    for k in keys:
        if k not in ok:
            out[k] = (float("nan"), "too few" if k in has else "no data")
            continue
        tol = z * float(np.hypot(se_real[k], se_emu[k]))
        out[k] = (tol, "pass" if abs(values_emu[k] - values_real[k]) <= tol else "fail")
    return out, z
