#!/usr/bin/python3
"""Validates real outputs of `slammot run`, `slammot kitti`, `slammot eval` and `slammot fidelity` against the JSON
Schemas in docs/schemas (python3-jsonschema), checks that every JSON file they write carries
schema_version, and that a copy with one key renamed or removed fails its schema (so the schemas
are strict enough to catch a renamed key of docs/results-json.md)."""

import argparse
import copy
import json
import pathlib
import shutil
import subprocess
import sys

import jsonschema


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    if done.returncode != 0:
        sys.exit(f"FAILED ({done.returncode}): {' '.join(map(str, cmd))}\n{done.stdout}")


def produce(slammot, work):
    """Real outputs: a short smoke run, its export replayed in full and tracking-only mode,
    `slammot eval` of the replay's results with the sweep, fidelity and the transfer check."""
    if work.exists():
        shutil.rmtree(work)
    work.mkdir(parents=True)
    run([slammot, "run", "smoke", "--frames", "6", "--method", "all", "--quiet",
         "--no-report", "--out", work / "run"])
    run([slammot, "export", "smoke", "--frames", "6", "--out", work / "export"])
    run([slammot, "kitti", "--root", work / "export", "--method", "conf", "--mode", "full",
         "--quiet", "--out", work / "kitti_full"])
    run([slammot, "kitti", "--root", work / "export", "--method", "all", "--mode",
         "tracking", "--no-sweep", "--quiet", "--out", work / "kitti_tracking"])
    run([slammot, "eval", "--gt", work / "export", "--results", work / "kitti_full" / "conf" / "data",
         "--seqmap", work / "export" / "evaluate_tracking.seqmap", "--class", "all", "--sweep",
         "--out", work / "eval"])
    # fidelity with the export as both sides (a KITTI root either way): the schema, not the verdicts
    run([slammot, "fidelity", "--kitti", work / "export", "--detections", work / "export" / "detections",
         "--seqmap", work / "export" / "evaluate_tracking.seqmap", "--poses", work / "export" / "poses",
         "--profile", "pvrcnn", "--scenario", "smoke", "--frames", "6", "--out", work / "fidelity"])
    # the transfer check needs all four trackers on both sides (hence --method all above)
    run([slammot, "fidelity", "--transfer", "--suite", work / "run", "--kitti-results",
         work / "kitti_tracking", "--out", work / "transfer"])
    return {
        work / "transfer" / "transfer.json": "transfer",
        work / "fidelity" / "fidelity.json": "fidelity",
        work / "run" / "results.json": "run-results",
        work / "run" / "run_config.json": "run-config",
        work / "kitti_full" / "results.json": "kitti-results",
        work / "kitti_tracking" / "results.json": "kitti-results",
        work / "eval" / "eval.json": "eval",
    }


def validator(schemas, name):
    schema = json.loads((schemas / f"{name}.schema.json").read_text())
    jsonschema.Draft202012Validator.check_schema(schema)
    return jsonschema.Draft202012Validator(schema)


def mutations(doc):
    """(description, mutated copy): each required key at the top and in the first method or
    class entry renamed (suffix _x) and removed."""
    targets = [([], doc)]
    for list_key in ("methods", "classes"):
        if isinstance(doc.get(list_key), list) and doc[list_key] and isinstance(doc[list_key][0], dict):
            targets.append(([list_key, 0], doc[list_key][0]))
    for path, node in targets:
        for key in list(node):
            for how in ("renamed", "removed"):
                out = copy.deepcopy(doc)
                parent = out
                for step in path:
                    parent = parent[step]
                value = parent.pop(key)
                if how == "renamed":
                    parent[key + "_x"] = value
                yield f"{'.'.join(map(str, path + [key]))} {how}", out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--slammot", required=True, type=pathlib.Path)
    ap.add_argument("--schemas", required=True, type=pathlib.Path)
    ap.add_argument("--work", required=True, type=pathlib.Path)
    a = ap.parse_args()
    files = produce(a.slammot, a.work)
    failures = []
    for path in sorted(a.work.rglob("*.json")):
        if "schema_version" not in json.loads(path.read_text()):
            failures.append(f"{path}: no schema_version")
    for path, name in files.items():
        v = validator(a.schemas, name)
        doc = json.loads(path.read_text())
        for e in v.iter_errors(doc):
            failures.append(f"{path} vs {name}: {'/'.join(map(str, e.absolute_path))}: {e.message}")
        caught = 0
        for what, mutated in mutations(doc):
            if v.is_valid(mutated):
                # Optional keys (present only in some modes) may go, but none may be renamed.
                if what.endswith("renamed") or what.split()[0].split(".")[-1] in v.schema.get("required", []):
                    failures.append(f"{path} vs {name}: still valid with {what}")
            else:
                caught += 1
        print(f"{path.relative_to(a.work)}: valid against {name}.schema.json; {caught} mutated copies rejected")
    if failures:
        print("\n".join(failures))
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
