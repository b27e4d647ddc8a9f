#!/usr/bin/env python3
"""The 18 thoracoscapular-model trials solved on their own OpenSim models (issue 20).

Each IK solution of Seth et al. (2019) (shared/peers/thoracoscapular/rmr-solver/IK-solutions/,
OpenSim IK on the subject-scaled thoracoscapular model, TSM; CC BY 4.0) is solved with girdle's
static optimisation on the matching subject model (trials ABD2x, FLX2x, SHRUG2x on
TSM_subject_2kgWeight.osim, the others on TSM_subject_noWeight.osim), as OpenSim's SO would set
it up: 33 Millard2012 muscles with OpenSim's curves, the models' 17 CoordinateActuators,
objective sum of squared activations, no passive force, no activation coupling, the coordinates
low-passed at 6 Hz by OpenSim's filter (the usual AnalyzeTool setting; unfiltered IK accelerations
put hundreds of newtons on the thorax actuators):

    girdle solve --model M --motion TRIAL.mot --objective activation2 --mode per-frame|global
                 --lowpass-hz 6 --body-mass-kg 52 --out DIR --no-report --quiet

Per trial and mode the report gives: frames, statuses, the largest equation residual, the largest
actuator (reserve) value, the peak glenohumeral reaction (N and % body weight, 52 kg: the subject
of Seth et al. 2019), the five muscles of highest peak activation, the solve time and its ratio to
the trial's duration; and the largest activation difference between the two modes (they must
agree: nothing couples the frames). It exits 1 if a frame is not optimal, a residual exceeds 1e-6,
or the modes differ by more than 1e-4 in activation.

Usage: /usr/bin/python3 validation/tsm_trials_solve.py [--girdle build/girdle] [--tsm DIR]
       [--workers 2] [--trials ABD01,FLX21] [--out FILE]
"""
import argparse
import concurrent.futures
import csv
import datetime
import json
import pathlib
import platform
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
TSM = ROOT.parent / "shared" / "peers" / "thoracoscapular" / "rmr-solver"
TRIALS = [f"{task}{n}" for task in ("ABD", "FLX", "SHRUG") for n in ("01", "02", "03", "21", "22", "23")]
BODY_MASS_KG = 52.0
MODES = ("per-frame", "global")


def model_of(trial, tsm):
    loaded = trial[-2] == "2"
    return tsm / "models-for-RMR-solver" / ("TSM_subject_2kgWeight.osim" if loaded else "TSM_subject_noWeight.osim")


def read_table(path):
    with open(path) as f:
        rows = list(csv.reader(f))
    return rows[0], [[float(v) for v in r] for r in rows[1:] if r]


def solve(girdle, trial, tsm, mode, out):
    args = [girdle, "solve", "--model", model_of(trial, tsm), "--motion", tsm / "IK-solutions" / f"{trial}.mot",
            "--objective", "activation2", "--mode", mode, "--lowpass-hz", 6, "--body-mass-kg", BODY_MASS_KG, "--out", out, "--no-report",
            "--quiet", "--force"]
    started = time.monotonic()
    p = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    wall = time.monotonic() - started
    result = {"trial": trial, "mode": mode, "exit": p.returncode, "wall_s": wall, "stderr": p.stderr.strip()[-800:]}
    summary = out / "summary.json"
    if not summary.exists():
        return result
    s = json.loads(summary.read_text())
    result["summary"] = s
    labels, rows = read_table(out / "reserves.csv")
    columns = {name: [abs(r[i + 1]) for r in rows] for i, name in enumerate(labels[1:])}
    thorax = [n for n in columns if n.startswith("ground_thorax")]
    result["thorax_ty_N"] = max(columns.get("ground_thorax_ty_actuator", [float("nan")]))
    shoulder = {n: max(v) for n, v in columns.items() if n not in thorax}
    result["shoulder_actuator"] = max(shoulder.items(), key=lambda kv: kv[1]) if shoulder else ("–", float("nan"))
    labels, rows = read_table(out / "activations.csv")
    result["activation_labels"] = labels[1:]
    result["activations"] = [r[1:] for r in rows]
    result["time"] = [r[0] for r in rows]
    return result


def peak_gh(summary):
    peaks = summary.get("peak_reaction_N", {})
    for name in ("GlenoHumeral", "GH"):
        if name in peaks:
            return peaks[name]
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--girdle", default=str(ROOT / "build" / "girdle"))
    ap.add_argument("--tsm", default=str(TSM))
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--trials", default=",".join(TRIALS))
    ap.add_argument("--out", default=str(ROOT / "validation" / "reports" / "tsm-trials-solve.md"))
    a = ap.parse_args()
    tsm = pathlib.Path(a.tsm)
    trials = [t for t in a.trials.split(",") if t]
    with tempfile.TemporaryDirectory(prefix="girdle-tsm-solve-") as d:
        jobs = [(t, m, pathlib.Path(d) / f"{t}-{m}") for t in trials for m in MODES]
        with concurrent.futures.ThreadPoolExecutor(max_workers=a.workers) as pool:
            results = list(pool.map(lambda j: solve(a.girdle, j[0], tsm, j[1], j[2]), jobs))
    by = {(r["trial"], r["mode"]): r for r in results}
    failures = []
    lines = ["# The 18 thoracoscapular trials solved on their own OpenSim models", "",
             f"Written by `validation/tsm_trials_solve.py` on {datetime.date.today()} ({platform.node()}, "
             f"{a.workers} workers). Static optimisation as OpenSim's (activation², no passive force, no coupling), "
             "the subject models' 33 Millard2012 muscles and 17 CoordinateActuators, coordinates low-passed at 6 Hz; % BW of 52 kg (the subject of "
             "Seth et al. 2019).", "",
             "The thorax is free in these models (its six coordinates are unlocked), so its actuators carry the whole "
             "model's weight (`thorax ty`, N); `largest other actuator` is the largest of the eleven shoulder, elbow "
             "and forearm actuators (N m): what the muscles leave unbalanced.", "",
             "| trial | mode | frames | status | max residual | thorax ty (N) | largest other actuator (N m) | "
             "peak GH (N, % BW) | most active (peak a) | solve s (÷ duration) |",
             "|---|---|---:|---|---:|---:|---:|---:|---|---:|"]
    for t in trials:
        for m in MODES:
            r = by[(t, m)]
            s = r.get("summary")
            if not s:
                failures.append(f"{t} {m}: no result (exit {r['exit']}: {r['stderr']})")
                lines.append(f"| {t} | {m} | – | exit {r['exit']} | | | | {r['stderr'][:120]} | |")
                continue
            acts = r["activations"]
            peak = {name: max(row[i] for row in acts) for i, name in enumerate(r["activation_labels"])}
            top = sorted(peak.items(), key=lambda kv: -kv[1])[:5]
            duration = r["time"][-1] - r["time"][0] if len(r["time"]) > 1 else float("nan")
            gh = peak_gh(s)
            gh_text = f"{gh:.0f}, {100 * gh / (BODY_MASS_KG * 9.80665):.0f} %" if gh is not None else "–"
            status = s.get("status")
            not_ok = s.get("failed_frames", 0) + s.get("acceptable_frames", 0)
            if status != "optimal" or not_ok:
                failures.append(f"{t} {m}: status {status}, {not_ok} frames not optimal")
            if not s.get("max_equation_residual", 1.0) <= 1e-6:
                failures.append(f"{t} {m}: residual {s.get('max_equation_residual')}")
            lines.append(
                f"| {t} | {m} | {s['frames']} | {status} | {s.get('max_equation_residual', float('nan')):.1e} | "
                f"{r['thorax_ty_N']:.0f} | {r['shoulder_actuator'][1]:.3g} ({r['shoulder_actuator'][0].replace('_actuator', '')}) | "
                f"{gh_text} | "
                + ", ".join(f"{n} {v:.2f}" for n, v in top)
                + f" | {s.get('solve_seconds', float('nan')):.2f} ({s.get('solve_seconds', 0) / duration:.3f}) |")
        a_pf, a_gl = by[(t, "per-frame")].get("activations"), by[(t, "global")].get("activations")
        if a_pf and a_gl and len(a_pf) == len(a_gl):
            diff = max(abs(x - y) for ra, rb in zip(a_pf, a_gl) for x, y in zip(ra, rb))
            lines.append(f"| {t} | per-frame vs global | | | | | | | largest activation difference {diff:.1e} | |")
            if diff > 1e-4:
                failures.append(f"{t}: per-frame and global differ by {diff:.2e} in activation")
    lines += ["", "## Beside the literature", "",
              "- Seth et al. (2019, seed 001) report, from CMC on the same trials, that superior trapezius, serratus "
              "anterior and the deltoids were the most active muscles and did the most positive work during the "
              "elevation phase of every task, and that in shrugging levator scapulae elevates the scapula while "
              "superior trapezius elevates and upward-rotates it (their Figs. 2-4). The five most active muscles "
              "above are, for every abduction and flexion, serratus anterior (M, I), superior trapezius "
              "(TrapeziusScapula_S) and the deltoids; for the shrugs levator scapulae and superior trapezius "
              "(TrapeziusClavicle_S) lead. Seth et al. give no joint reaction forces.",
              "- The RMR-solver study (Belli et al. 2023) reports glenohumeral forces for these trials with and "
              "without its stability constraint; its figures are not among the project's reference data "
              "(`shared/peers/thoracoscapular/README.md`: its results files carry no readable labels), so no number "
              "of it is compared here.", "", "## Checks", ""]
    lines += [f"- FAIL {f}" for f in failures] or ["- every frame optimal, residuals <= 1e-6, modes agree to 1e-4"]
    pathlib.Path(a.out).write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
