#!/usr/bin/env python3
"""Determinism (issue 18): the same inputs give byte-identical result files, timing fields and
the folder's own name aside,
  1. across two runs of the same solve (the default abduction, global mode);
  2. across two runs in per-frame mode;
  3. across worker counts of a study (1 and 2 workers, merged tables);
and where two methods solve the same problem, the same numbers: per-frame and global mode
without coupling between frames agree to 1e-6 in every activation (the same convex QP per frame;
Ipopt's iterates differ, so the bytes do not).

Usage: python3 tests/determinism/run_determinism.py GIRDLE ROOT
"""
import csv
import json
import pathlib
import re
import subprocess
import sys
import tempfile

TIMING_KEYS = re.compile(r"_seconds$|^seconds$|_utc$")
TIMING_ROWS = re.compile(r"<tr><th>[^<]*\btime \(s\)</th>.*?</tr>")


def run(girdle, *args):
    p = subprocess.run([girdle, *map(str, args)], capture_output=True, text=True)
    if p.returncode != 0:
        sys.exit(f"girdle {' '.join(map(str, args))} failed ({p.returncode}): {p.stderr}")
    return p.stdout


def without_timing(value):
    if isinstance(value, dict):
        return {k: without_timing(v) for k, v in value.items() if not TIMING_KEYS.search(k)}
    if isinstance(value, list):
        return [without_timing(v) for v in value]
    return value


def normalised(path, folder):
    text = path.read_text(errors="replace")
    if path.suffix == ".json":
        return json.dumps(without_timing(json.loads(text)), sort_keys=True)
    if path.suffix == ".html":
        text = TIMING_ROWS.sub("", text)
    return text.replace(str(folder), "FOLDER").replace(folder.name, "FOLDER")


def compare_folders(a, b, what):
    names_a = sorted(p.relative_to(a) for p in a.rglob("*") if p.is_file())
    names_b = sorted(p.relative_to(b) for p in b.rglob("*") if p.is_file())
    if names_a != names_b:
        return [f"{what}: different files: {set(names_a) ^ set(names_b)}"]
    return [f"{what}: {n} differs" for n in names_a if normalised(a / n, a) != normalised(b / n, b)]


def table(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(x) for x in r] for r in rows[1:]]


def main():
    girdle, root = sys.argv[1], pathlib.Path(sys.argv[2])
    failures = []
    with tempfile.TemporaryDirectory() as tmp:
        t = pathlib.Path(tmp)
        for mode in ("global", "per-frame"):
            for k in (1, 2):
                run(girdle, "solve", "--mode", mode, "--out", t / f"{mode}{k}")
            failures += compare_folders(t / f"{mode}1", t / f"{mode}2", f"two {mode} solves")
        for mode in ("global", "per-frame"):
            run(girdle, "solve", "--mode", mode, "--no-coupling", "--out", t / f"{mode}-uncoupled")
        h1, g = table(t / "global-uncoupled" / "activations.csv")
        h2, p = table(t / "per-frame-uncoupled" / "activations.csv")
        worst = max(abs(x - y) for rg, rp in zip(g, p) for x, y in zip(rg, rp))
        print(f"per-frame against global without coupling: largest activation difference {worst:.2e}")
        if h1 != h2 or len(g) != len(p) or worst > 1e-6:
            failures.append(f"per-frame and global without coupling differ by {worst:.2e} (limit 1e-6)")
        study = t / "study.yaml"
        study.write_text((root / "examples/studies/seed002_population.yaml").read_text().replace("count: 1000", "count: 4"))
        for workers in (1, 2):
            run_dir = t / f"run{workers}"
            run(girdle, "study", "plan", study, "--out", run_dir)
            run(girdle, "study", "run", run_dir, "--workers", workers)
            run(girdle, "study", "merge", run_dir)
        failures += compare_folders(t / "run1" / "merged", t / "run2" / "merged", "a study on 1 and on 2 workers")
    for f in failures:
        print("FAIL", f)
    print(f"{len(failures)} determinism failures")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
