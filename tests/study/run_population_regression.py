#!/usr/bin/env python3
"""Population regression (issue 18): 100 subjects of seed 002's population study
(examples/studies/seed002_population.yaml, count 100) on 2 workers must all be solved to
optimal (status ok: the subjects whose muscles need reserves too, through the lexicographic
refinement of optim/sharing_solver.hpp), and their peak GH force and DLTa force at 90 deg must
equal the stored ones (tests/data/population/seed002_100.csv) within 1e-3 relative + 0.5 N. A model or solver change that moves the numbers regenerates the
stored table (--update), and the commit says why.

Usage: python3 tests/study/run_population_regression.py GIRDLE ROOT [--update]
"""
import csv
import pathlib
import subprocess
import sys
import tempfile

STORED = "tests/data/population/seed002_100.csv"
RESULTS = ("ok",)


def run(girdle, *args):
    p = subprocess.run([girdle, *map(str, args)], capture_output=True, text=True)
    if p.returncode not in (0, 3):
        sys.exit(f"girdle {' '.join(map(str, args))} failed ({p.returncode}): {p.stderr[-2000:]}")


def population(girdle, root, tmp):
    study = tmp / "study.yaml"
    text = (root / "examples/studies/seed002_population.yaml").read_text()
    assert "  count: 1000\n" in text, "the study file's count line changed"
    study.write_text(text.replace("  count: 1000\n", "  count: 100\n"))
    run_dir = tmp / "run"
    run(girdle, "study", "plan", study, "--out", run_dir)
    run(girdle, "study", "run", run_dir, "--workers", 2)
    run(girdle, "study", "merge", run_dir)
    with open(run_dir / "merged" / "subjects.csv", newline="") as f:
        subjects = {r["subject"]: r for r in csv.DictReader(f)}
    peak = {}
    with open(run_dir / "merged" / "curves.csv", newline="") as f:
        for r in csv.DictReader(f):
            if r["reactions_N.GH_f"]:
                peak[r["subject"]] = max(peak.get(r["subject"], 0.0), float(r["reactions_N.GH_f"]))
    return [{"subject": s, "status": r["status"], "peak_GH_N": f"{peak.get(s, float('nan')):.6g}",
             "DLTa_90deg_N": f"{float(r['forces.DLTa@90deg'] or 'nan'):.6g}"} for s, r in sorted(subjects.items())]


def close(a, b):
    return abs(a - b) <= 1e-3 * abs(b) + 0.5


def main():
    girdle, root = sys.argv[1], pathlib.Path(sys.argv[2]).resolve()
    with tempfile.TemporaryDirectory() as tmp:
        rows = population(girdle, root, pathlib.Path(tmp))
    statuses = {}
    for r in rows:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    print(f"{len(rows)} subjects: " + ", ".join(f"{k} {v}" for k, v in sorted(statuses.items())))
    if "--update" in sys.argv:
        with open(root / STORED, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        print(f"wrote {STORED}")
        return
    failures = [f"{r['subject']}: status {r['status']}" for r in rows if r["status"] not in RESULTS]
    with open(root / STORED, newline="") as f:
        stored = {r["subject"]: r for r in csv.DictReader(f)}
    if set(stored) != {r["subject"] for r in rows}:
        failures.append("the subjects differ from the stored table's")
    worst = 0.0
    for r in rows:
        s = stored.get(r["subject"])
        if not s:
            continue
        for key in ("peak_GH_N", "DLTa_90deg_N"):
            a, b = float(r[key]), float(s[key])
            worst = max(worst, abs(a - b) / max(abs(b), 1.0))
            if not close(a, b):
                failures.append(f"{r['subject']} {key}: {a} against the stored {b}")
    print(f"largest relative difference from the stored table: {worst:.2e}")
    for f in failures:
        print("FAIL", f)
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
