"""What every report page shares: matplotlib (optional), atomic writes, CSV reading, series styles
that keep coinciding curves visible, and the HTML skeleton."""

import csv
import html
import math
import os
import sys

try:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    HAVE_MPL = True
except ImportError:  # Debian: python3-matplotlib
    plt = None
    MaxNLocator = None
    HAVE_MPL = False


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
    return os.path.basename(path)


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path, newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


def read_json(path, required=True):
    import json
    if not os.path.exists(path):
        if required:
            raise SystemExit(f"report.py: {path} is missing")
        return {}
    with open(path, encoding="utf-8") as f:
        try:
            return json.load(f)
        except ValueError as e:
            raise SystemExit(f"report.py: {path}: not valid JSON ({e})")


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


STYLES = [("o", "-"), ("s", "--"), ("^", ":"), ("D", "-."), ("v", (0, (5, 1, 1, 1))),
          ("P", (0, (1, 2))), ("X", (0, (8, 2)))]


def series_style(i):
    """Marker and dash pattern per series, so coinciding curves stay distinguishable."""
    marker, line = STYLES[i % len(STYLES)]
    return {"marker": marker, "linestyle": line, "ms": 5, "mfc": "none", "color": f"C{i % 10}"}


def same_series(a, b):
    """Equal value lists (NaN equal to NaN)."""
    if len(a) != len(b):
        return False
    for x, y in zip(a, b):
        if not (x == y or (isinstance(x, float) and isinstance(y, float) and math.isnan(x)
                           and math.isnan(y))):
            return False
    return True


def coinciding(series):
    """label -> the earlier label whose (x, y) data are identical, for each series that has one.
    `series` is a list of (label, xs, ys) in drawing order."""
    out = {}
    for i, (label, xs, ys) in enumerate(series):
        for prev, pxs, pys in series[:i]:
            if prev not in out and same_series(xs, pxs) and same_series(ys, pys):
                out[label] = prev
                break
    return out


def same_rows(rows_by_method, methods, keys):
    """method -> the earlier method whose rows are identical on `keys` (plots that would repeat
    another method's picture say so)."""
    sig = {m: [tuple(r[k] for k in keys) for r in rows_by_method.get(m, [])] for m in methods}
    out = {}
    for i, m in enumerate(methods):
        for prev in methods[:i]:
            if prev not in out and sig[m] and sig[m] == sig[prev]:
                out[m] = prev
                break
    return out


def legend_label(label, twins):
    return f"{label} (= {twins[label]})" if label in twins else label


def coincide_note(twins):
    """A sentence naming the series drawn on top of an identical one, or ''."""
    if not twins:
        return ""
    pairs = "; ".join(f"{a} = {b}" for a, b in twins.items())
    return f"Identical values (the curves lie on each other, told apart by marker and dash): {pairs}."


def esc(v):
    return html.escape(str(v), quote=True)


def cell(v, fmt):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    try:
        return fmt.format(v)
    except (TypeError, ValueError):
        return esc(v)


def table(head, rows):
    """head: column titles; rows: lists of already formatted cell texts (escaped)."""
    out = ["<table><tr>" + "".join(f"<th>{esc(h)}</th>" for h in head) + "</tr>"]
    out += ["<tr>" + "".join(f"<td>{v}</td>" for v in r) + "</tr>" for r in rows]
    return "\n".join(out) + "\n</table>"


def figure(caption, name, note=""):
    """A plot section: heading, image (alt = the caption), optional note."""
    if not name:
        return ""
    anchor = "fig-" + os.path.splitext(name)[0]
    out = (f"<section class='figure' id='{esc(anchor)}'><h3>{esc(caption)}</h3>"
           f"<img src=\"{esc(name)}\" alt=\"{esc(caption)}\">")
    if note:
        out += f"<p class='note'>{esc(note)}</p>"
    return out + "</section>"


def section(sid, title, body):
    return f"<section id='{esc(sid)}'><h2>{esc(title)}</h2>\n{body}\n</section>"


def key_values(pairs):
    """A two-column table of (key, value); multi-line values (YAML) go in <pre>."""
    rows = []
    for k, v in pairs:
        if v is None or v == "" or v == [] or v == {}:
            continue
        if isinstance(v, (list, dict)):
            import json
            v = json.dumps(v)
        text = str(v)
        value = f"<pre>{esc(text)}</pre>" if "\n" in text.strip() else esc(text)
        rows.append(f"<tr><th>{esc(k)}</th><td class='kv'>{value}</td></tr>")
    return "<table class='kv'>" + "\n".join(rows) + "</table>"


def no_mpl_warning(what):
    warn(f"matplotlib not found (install python3-matplotlib): {what} without plots")
    return ("<div class='warn'>matplotlib was not available: plots omitted "
            "(install python3-matplotlib and rerun scripts/report.py).</div>")


STYLE = """<style>
body{font-family:sans-serif;margin:24px;color:#222;max-width:1500px}
table{border-collapse:collapse;margin:8px 0}
td,th{border:1px solid #bbb;padding:3px 8px;text-align:right;font-size:13px}
th{background:#eee} td:first-child{text-align:left;font-weight:bold}
table.kv th{text-align:left;vertical-align:top} td.kv{text-align:left;font-weight:normal}
pre{margin:0;font-size:12px;white-space:pre-wrap}
img{max-width:100%;border:1px solid #ddd;margin:6px 0}
.warn{background:#fff3cd;border:1px solid #e0b000;padding:8px;margin:8px 0}
.note{color:#555;font-size:12px} .bad{color:#b00}
</style>"""


def page(title, body):
    return (f"<!DOCTYPE html>\n<html lang='en'><head><meta charset='utf-8'><title>{esc(title)}"
            f"</title>{STYLE}</head><body>\n{body}\n</body></html>\n")


def data_links(folder, extra=()):
    files = sorted(f for f in os.listdir(folder) if f.endswith(".csv")) + list(extra)
    return "<p>" + " ".join(f"<a href=\"{esc(c)}\">{esc(c)}</a>" for c in files) + "</p>"
