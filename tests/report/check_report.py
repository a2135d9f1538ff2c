#!/usr/bin/python3
"""Runs a command's report on a small real output and checks the page (ctest, tests/report).

    check_report.py run   SLAMMOT OUT   `slammot run smoke --method all`, then its report.html
    check_report.py kitti SLAMMOT OUT   `slammot export smoke`, `slammot kitti` on it, report.html
    check_report.py eval  SLAMMOT OUT   `slammot eval --sweep` of the kitti step's conf results
    check_report.py selftest            the checker rejects broken pages (so it can fail)

The page is parsed with html.parser: every expected section is there, every expected plot is an
<img> whose file is a PNG, and every <img> has exactly a src and a non-empty alt equal to its
figure's caption (an unquoted apostrophe in an alt splits it into stray attributes).
"""

import json
import os
import shutil
import subprocess
import sys
from html.parser import HTMLParser


class Page(HTMLParser):
    def __init__(self):
        super().__init__()
        self.ids, self.imgs, self.text, self._h3 = set(), [], [], None
        self._in_h3 = False

    def handle_starttag(self, tag, attrs):
        a = dict(attrs)
        if "id" in a:
            self.ids.add(a["id"])
        if tag == "h3":
            self._in_h3, self._h3 = True, ""
        if tag == "img":
            self.imgs.append((attrs, self._h3))

    def handle_endtag(self, tag):
        if tag == "h3":
            self._in_h3 = False

    def handle_data(self, data):
        self.text.append(data)
        if self._in_h3:
            self._h3 += data


def problems(html_text, folder, sections, images, phrases):
    p = Page()
    p.feed(html_text)
    out = [f"section '{s}' missing" for s in sections if s not in p.ids]
    srcs = set()
    for attrs, caption in p.imgs:
        names = [k for k, _ in attrs]
        a = dict(attrs)
        if sorted(names) != ["alt", "src"]:
            out.append(f"<img> attributes {names}: want exactly src and alt (malformed alt?)")
        if not a.get("alt"):
            out.append(f"<img src={a.get('src')}> without alt text")
        elif caption is not None and a["alt"] != caption:
            out.append(f"<img src={a.get('src')}> alt '{a['alt']}' is not its caption '{caption}'")
        srcs.add(a.get("src"))
    for name in images:
        if name not in srcs:
            out.append(f"plot {name} not in the page")
        elif folder is not None:
            path = os.path.join(folder, name)
            with open(path, "rb") as f:
                if f.read(8) != b"\x89PNG\r\n\x1a\n" or os.path.getsize(path) < 2000:
                    out.append(f"{path} is not a real PNG")
    text = " ".join(p.text)
    out += [f"text '{t}' missing" for t in phrases if t not in text]
    return out


def run(cmd):
    print("+", " ".join(cmd), flush=True)
    r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if r.returncode != 0:
        raise SystemExit(f"exit {r.returncode}:\n{r.stdout}")
    if "warning: report.py" in r.stdout or "report.py failed" in r.stdout:
        raise SystemExit(f"the report did not render:\n{r.stdout}")
    return r.stdout


def load(path):
    with open(path, encoding="utf-8") as f:
        return json.load(f)


def check_run(slammot, out):
    d = os.path.join(out, "run")
    run([slammot, "run", "smoke", "--frames", "30", "--method", "all", "--out", d, "--force",
         "--quiet"])
    res, cfg = load(os.path.join(d, "results.json")), load(os.path.join(d, "run_config.json"))
    methods = [m["method"] for m in res["methods"]]
    images = ["bev.png", "ego_error.png", "timing.png"]
    images += [f"timeline_{m}.png" for m in methods] + [f"object_errors_{m}.png" for m in methods]
    if any(m["id_recovery"] for m in res["methods"]):
        images.append("id_recovery.png")
    sections = ["run", "metrics", "id-recovery", "plots", "object-errors", "configuration", "data"]
    phrases = [cfg["scenario_description"], cfg["version"], str(res["seed"]), "detector_yaml"]
    return d, sections, images, phrases


def check_kitti(slammot, out):
    exp, d = os.path.join(out, "export"), os.path.join(out, "kitti")
    shutil.rmtree(exp, ignore_errors=True)
    run([slammot, "export", "smoke", "--frames", "100", "--out", exp])
    run([slammot, "kitti", "--root", exp, "--detections", os.path.join(exp, "detections"),
         "--seqmap", os.path.join(exp, "evaluate_tracking.seqmap"), "--poses",
         os.path.join(exp, "poses"), "--mode", "tracking", "--method", "conf,ab3dmot", "--out", d,
         "--force", "--quiet"])
    res = load(os.path.join(d, "results.json"))
    classes = {e["class"] for m in res["methods"] for e in m["evaluations"]
               if e["has_ground_truth"]}
    if not classes:  # the plots would go unchecked
        raise SystemExit(f"{d}: no class has ground truth in the export")
    images = [f"{k}_{c}.png" for c in classes for k in ("samota", "sequences")]
    sections = ["run", "timing", "configuration", "data"] + [f"class-{c}" for c in classes]
    return d, sections, images, [res["version"], "sAMOTA"]


def check_eval(slammot, out):
    kitti, d = os.path.join(out, "kitti"), os.path.join(out, "eval")
    run([slammot, "eval", "--gt", os.path.join(out, "export"), "--results",
         os.path.join(kitti, "conf", "data"), "--seqmap", os.path.join(kitti, "seqmap.txt"),
         "--class", "all", "--sweep", "--out", d])
    res = load(os.path.join(d, "eval.json"))
    classes = [c["class"] for c in res["classes"] if c["has_ground_truth"]]
    if not classes:
        raise SystemExit(f"{d}: no class has ground truth in the export")
    images = [f"{k}_{c}.png" for c in classes for k in ("samota", "sequences")]
    return d, ["run", "data"] + [f"class-{c}" for c in classes], images, [res["version"]]


def selftest():
    good = ("<section id='a'><h3>Bird's-eye view</h3><img src=\"x.png\" alt=\"Bird&#x27;s-eye "
            "view\"></section>")
    broken = "<section id='a'><h3>Bird's-eye view</h3><img src='x.png' alt='Bird's-eye view'>"
    assert problems(good, None, ["a"], ["x.png"], ["Bird"]) == [], problems(good, None, ["a"],
                                                                               ["x.png"], [])
    found = problems(broken, None, ["a", "b"], ["x.png", "y.png"], ["nowhere"])
    for want in ("attributes", "section 'b'", "plot y.png", "text 'nowhere'"):
        assert any(want in f for f in found), (want, found)
    print("selftest: the checker accepts a good page and names each fault of a broken one")


def main(argv):
    if argv[1:] == ["selftest"]:
        selftest()
        return 0
    if len(argv) != 4 or argv[1] not in ("run", "kitti", "eval"):
        print(__doc__, file=sys.stderr)
        return 2
    step = {"run": check_run, "kitti": check_kitti, "eval": check_eval}[argv[1]]
    folder, sections, images, phrases = step(argv[2], argv[3])
    with open(os.path.join(folder, "report.html"), encoding="utf-8") as f:
        found = problems(f.read(), folder, sections, images, phrases)
    leftovers = [f for f in os.listdir(folder) if f.endswith(".tmp")]
    found += [f"temporary file {f} left behind" for f in leftovers]
    for f in found:
        print(f"{folder}/report.html: {f}", file=sys.stderr)
    print(f"{folder}/report.html: {len(sections)} sections, {len(images)} plots checked")
    return 1 if found else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
