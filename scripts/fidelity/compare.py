"""The side-by-side comparison of one class: both sides' row values, standard errors, tolerance,
verdict and basis (measured, or an assumption for profiles not fitted to the real detector)."""

import numpy as np

from fidelity import bootstrap, records
from fidelity.rows import MIN_UNITS, ROWS, units_of


def _measure(side, cls):
    tables = records.build(side, cls)
    values = {key: fn(tables) for key, _, _, fn, _ in ROWS}
    se = bootstrap.standard_errors(tables, ROWS)
    counts = {name: int(len(tab.get("unit", []))) for name, tab in tables.items()}
    units = {row[0]: units_of(tables, row) for row in ROWS}
    return values, se, counts, units


def _num(x, nd=4):
    return round(float(x), nd) if np.isfinite(x) else None


def compare_class(real, emu, cls, measured):
    """measured: the emulator profile was fitted to the real side's detector, so verdicts count."""
    vr, ser, cr, ur = _measure(real, cls)
    ve, see, ce, ue = _measure(emu, cls)
    too_few = {k for k in vr if min(ur[k], ue[k]) < MIN_UNITS}
    verdict, z = bootstrap.verdicts(vr, ser, ve, see, too_few)
    no_emu = ce["gt"] == 0 and ce["det"] == 0
    rows = []
    for key, label, table, _, _ in ROWS:
        tol, v = verdict[key]
        if no_emu:
            v = "no data"
        rows.append({"key": key, "label": label, "table": table, "real": _num(vr[key]), "real_se": _num(ser[key]),
                     "emulator": _num(ve[key]), "emulator_se": _num(see[key]), "tolerance": _num(tol),
                     "units": {"real": ur[key], "emulator": ue[key]},
                     "verdict": v, "basis": "measured" if measured else "assumption"})
    judged = [r for r in rows if r["verdict"] in ("pass", "fail")]
    return {
        "class": cls, "status": "no data" if no_emu else "ok", "z": round(z, 4),
        "records": {"real": cr, "emulator": ce},
        "bootstrap_units": {"real": "sequence" if real.by_sequence else f"{records.BLOCK_FRAMES}-frame block",
                            "emulator": "sequence" if emu.by_sequence else f"{records.BLOCK_FRAMES}-frame block"},
        "rows": rows, "rows_judged": len(judged), "rows_failed": sum(r["verdict"] == "fail" for r in judged),
        "pass": bool(judged) and all(r["verdict"] == "pass" for r in judged),
    }


def _cell(x, nd=3):
    return "-" if x is None else f"{x:.{nd}f}"


def table_text(result):
    """Markdown table of one class."""
    out = [f"### {result['class']} ({result['status']}; z = {result['z']}, "
           f"{result['rows_judged']} rows judged, {result['rows_failed']} failed)", "",
           "| statistic | real | emulator | difference | tolerance | verdict | basis |", "|---|---|---|---|---|---|---|"]
    for r in result["rows"]:
        diff = None if r["real"] is None or r["emulator"] is None else r["emulator"] - r["real"]
        out.append(f"| {r['label']} | {_cell(r['real'])} | {_cell(r['emulator'])} | {_cell(diff)} | "
                   f"{_cell(r['tolerance'])} | {r['verdict']} | {r['basis']} |")
    return "\n".join(out) + "\n"
