"""report.html of a fidelity folder: a section per present output (fidelity.json, transfer.json)."""

import html
import json
import pathlib

STYLE = ("body{font-family:sans-serif;margin:24px}table{border-collapse:collapse}td,th{border:1px solid #bbb;"
         "padding:3px 8px;text-align:right}td:first-child{text-align:left}.fail{background:#f8d7da}"
         ".pass{background:#d4edda}")


def _cell(x):
    return "-" if x is None else (f"{x:.3f}" if isinstance(x, float) else html.escape(str(x)))


def _fidelity(doc):
    out = [f"<h2>Detector fidelity: {html.escape(doc['profile'])} vs {html.escape(doc['real_detector'])} "
           f"({doc['basis']})</h2>"]
    for c in doc["classes"]:
        out.append(f"<h3>{c['class']}: {c['status']}, {c['rows_judged']} rows judged, {c['rows_failed']} failed</h3>")
        out.append("<table><tr><th>statistic</th><th>real</th><th>emulator</th><th>tolerance</th><th>verdict</th></tr>")
        for r in c["rows"]:
            out.append(f"<tr class='{r['verdict']}'><td>{html.escape(r['label'])}</td><td>{_cell(r['real'])}</td>"
                       f"<td>{_cell(r['emulator'])}</td><td>{_cell(r['tolerance'])}</td><td>{r['verdict']}</td></tr>")
        out.append("</table>")
    return out


def _transfer(doc):
    out = ["<h2>Transfer: Kendall tau between tracker rankings (suite vs KITTI)</h2>",
           "<table><tr><th>class</th><th>metric</th><th>suite ranking</th><th>KITTI ranking</th><th>tau</th><th>verdict</th></tr>"]
    for e in doc["entries"]:
        s = " &gt; ".join(e.get("suite_rank", [])) or "-"
        k = " &gt; ".join(e.get("kitti_rank", [])) or "-"
        out.append(f"<tr class='{e['verdict']}'><td>{e['class']}</td><td>{e['metric']}</td><td>{s}</td><td>{k}</td>"
                   f"<td>{_cell(e['tau'])}</td><td>{e['verdict']}</td></tr>")
    return out + ["</table>"]


def write(folder):
    folder = pathlib.Path(folder)
    body = []
    for name, fn in (("fidelity.json", _fidelity), ("transfer.json", _transfer)):
        p = folder / name
        if p.is_file():
            body += fn(json.loads(p.read_text()))
    page = (f"<!DOCTYPE html>\n<html><head><meta charset='utf-8'><title>slammot fidelity</title><style>{STYLE}"
            "</style></head><body>\n<h1>slammot fidelity</h1>\n" + "\n".join(body) + "\n</body></html>\n")
    (folder / "report.html").write_text(page)
