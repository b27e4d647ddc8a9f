#!/usr/bin/env python3
"""Predicted against measured glenohumeral contact force: OrthoLoad patient S8R.

Runs girdle's measured-motion pipeline, as a user would, on the forward flexion with 2.4 kg of
a patient with an instrumented shoulder implant (tests/data/orthoload-s8r/, CC0 1.0, DOI
10.4121/86db1d7d-13d9-4631-9c6b-1e3134a1ab38; body weight 830 N):

  girdle subject fit TRIAL --body-mass-kg 84.6 --marker-map US2=US,RS2=RS --out subject.yaml --json
  girdle motion markers TRIAL --model subject.yaml --marker-map US2=US,RS2=RS [--weight GH=0] --out motion.sto
  girdle solve --model subject.yaml --motion motion.sto --set hand_load_kg=2.4 --body-mass-kg 84.6 --out DIR
  girdle compare loads DIR FORCES --joint GH --time-offset 0.812 --json

(the weights come from the subject fit's marker_weights: a GH marker it rejects is not
fitted). The time offset is the data's: the force file's first row, t = 0.812 s, is the
first .trc frame. It then checks the figures of issue 16 and writes
validation/reports/invivo-s8r.md:
  every frame assembled or bridged; median marker RMS <= 10 mm; optimal or within tolerance
  on >= 99 % of frames; no reserve above 1 N m; no joint reaction at rest (humeral elevation
  below 20 deg) above 50 % BW; RMSE of the GH resultant <= 15 % of the measured peak (the
  peer RMR solver on the thoracoscapular model: about 11 %). Standard library only.

Usage: python3 validation/invivo_s8r.py [--girdle build/girdle] [--out FILE] [--keep DIR]
"""
import argparse
import csv
import json
import pathlib
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parent.parent
DATA = ROOT / "tests" / "data" / "orthoload-s8r"
TRIAL = DATA / "transformed_MSffkg1.trc"
FORCES = DATA / "S8R_200809_1_39_MSffkg1_tx.txt"
MASS_KG = 84.6
BW_N = 830.0
HAND_KG = 2.4
OFFSET_S = 0.812
MAP = "US2=US,RS2=RS"


def run(args, log):
    t0 = time.monotonic()
    args = [str(x) for x in args]
    p = subprocess.run(args, capture_output=True, text=True)
    seconds = time.monotonic() - t0
    log.append((" ".join(str(a) for a in args[1:]), seconds, p.returncode))
    if p.returncode not in (0, 3):  # 3: solved, not every frame optimal (reported below)
        sys.exit(f"{' '.join(map(str, args))} failed ({p.returncode}):\n{p.stderr}")
    return p.stdout, seconds


def read_csv(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--girdle", default=str(ROOT / "build" / "girdle"))
    ap.add_argument("--out", default=str(ROOT / "validation" / "reports" / "invivo-s8r.md"))
    ap.add_argument("--keep", help="keep the intermediate files in this folder")
    a = ap.parse_args()
    work = pathlib.Path(a.keep) if a.keep else pathlib.Path(tempfile.mkdtemp(prefix="girdle-s8r-"))
    work.mkdir(parents=True, exist_ok=True)
    g = a.girdle
    log = []

    out, t_fit = run([g, "subject", "fit", TRIAL, "--body-mass-kg", MASS_KG, "--marker-map", MAP,
                      "--out", work / "subject.yaml", "--json"], log)
    fit = json.loads(out)
    weights = []
    for name, w in fit["marker_weights"].items():
        weights += ["--weight", f"{name}={w}"]
    out, t_ik = run([g, "motion", "markers", TRIAL, "--model", work / "subject.yaml", "--marker-map", MAP,
                     *weights, "--out", work / "motion.sto", "--residuals", work / "residuals.csv"], log)
    out, t_solve = run([g, "solve", "--model", work / "subject.yaml", "--motion", work / "motion.sto",
                        "--set", f"hand_load_kg={HAND_KG}", "--body-mass-kg", MASS_KG, "--out", work / "solve",
                        "--progress", "none", "--json"], log)
    summary = json.loads(out)
    out, _ = run([g, "compare", "loads", work / "solve", FORCES, "--joint", "GH", "--time-offset", OFFSET_S,
                  "--json"], log)
    cmp = json.loads(out)

    # Sensitivity: the same solve without each of the paper's two inequality sets, and with the
    # muscles that saturate where reserves appear made 30 % stronger.
    variants = {}
    for label, extra in (("without GH stability", ["--no-gh-stability"]),
                         ("without ST compression", ["--no-st-compression"]),
                         ("SRAi, PMN, DLTc, TRPc, SBCL x 1.3", [x for seg in ("SRAi", "PMN", "DLTc", "TRPc", "SBCL")
                                                                   for x in ("--set", f"weaken.{seg}=1.3")])):
        d = work / ("solve_" + str(len(variants)))
        o2, _ = run([g, "solve", "--model", work / "subject.yaml", "--motion", work / "motion.sto", "--set",
                     f"hand_load_kg={HAND_KG}", "--body-mass-kg", MASS_KG, "--out", d, "--progress", "none",
                     "--no-report", "--json", *extra], log)
        c2, _ = run([g, "compare", "loads", d, FORCES, "--joint", "GH", "--time-offset", OFFSET_S, "--json"], log)
        variants[label] = (json.loads(o2), json.loads(c2))

    # Kinematics.
    res = read_csv(work / "residuals.csv")
    rms = sorted(float(r["rms_mm"]) for r in res if r["rms_mm"] not in ("", "nan"))
    median_rms = rms[len(rms) // 2]
    statuses = {}
    for r in res:
        statuses[r["status"]] = statuses.get(r["status"], 0) + 1
    marker_cols = [c for c in res[0] if c.endswith("_mm") and c not in ("rms_mm", "worst_mm")]
    per_marker = {}
    for c in marker_cols:
        v = sorted(float(r[c]) for r in res if r[c] not in ("", "nan"))
        if v:
            per_marker[c[:-3]] = v[len(v) // 2]

    # Solve.
    frames = read_csv(work / "solve" / "frames.csv")
    n = len(frames)
    good = sum(1 for f in frames if f["within_tolerance"] == "1")
    reserves = read_csv(work / "solve" / "reserves.csv")
    worst_reserve = [max(abs(float(v)) for k, v in r.items() if k != "time") for r in reserves]
    over_1 = sum(1 for v in worst_reserve if v > 1.0)
    rn = read_csv(work / "solve" / "reactions_N.csv")
    act = read_csv(work / "solve" / "activations.csv")
    reserve_frames = [k for k, v in enumerate(worst_reserve) if v > 1.0]
    at_reserves = {}
    if reserve_frames:
        col = lambda name: [float(rn[k][name]) for k in reserve_frames]
        at_reserves = {
            "TS and AI contact force (N)": max(col("TS_proj_f") + col("AI_proj_f")),
            "conoid tension (N)": (min(col("CONOID_f")), max(col("CONOID_f"))),
            "muscles at full activation": sorted({n for k in reserve_frames for n, v in act[k].items()
                                                  if n != "time" and float(v) > 0.99}),
        }
    bw = read_csv(work / "solve" / "reactions_BW.csv")
    joints = [c[:-2] for c in bw[0] if c.endswith("_f") and not c.endswith("Fixed_f")]
    rest = [k for k, f in enumerate(frames) if float(f["humerus_elevation_deg"]) < 20.0]
    rest_peak = {j: max(float(bw[k][j + "_f"]) for k in rest) for j in joints} if rest else {}
    pipeline_s = t_fit + t_ik + t_solve
    duration_s = float(frames[-1]["time"]) - float(frames[0]["time"])

    rmse_pct = cmp["resultant"]["rmse_percent_of_measured_peak"]
    checks = [
        ("every frame assembled or bridged", statuses.get("unassembled", 0) == 0,
         ", ".join(f"{k} {v}" for k, v in sorted(statuses.items()))),
        ("median marker RMS <= 10 mm", median_rms <= 10.0, f"{median_rms:.2f} mm"),
        ("optimal or within tolerance on >= 99 % of frames", good >= 0.99 * n, f"{good} of {n} ({summary['status']})"),
        ("no reserve above 1 N m", over_1 == 0, f"largest {max(worst_reserve):.2f} N m; {over_1} of {n} frames above 1 N m"),
        ("no joint reaction at rest above 50 % BW", all(v <= 50.0 for v in rest_peak.values()),
         ", ".join(f"{j} {v:.0f}" for j, v in rest_peak.items() if v >= 5.0) + f" % BW over {len(rest)} frames"),
        ("RMSE of the GH resultant <= 15 % of the measured peak", rmse_pct <= 15.0,
         f"{rmse_pct:.1f} % ({cmp['resultant']['rmse_N']:.0f} N of {cmp['resultant']['measured_peak']['F_N']:.0f} N)"),
        ("pipeline faster than the motion lasts", pipeline_s < duration_s,
         f"{pipeline_s:.1f} s for {duration_s:.1f} s (ratio {pipeline_s / duration_s:.2f})"),
    ]
    write_report(a.out, fit, cmp, checks, per_marker, log, summary, variants, at_reserves)
    passed = sum(1 for _, ok, _ in checks if ok)
    print(f"{passed} of {len(checks)} checks hold; report {a.out}")
    for name, ok, figure in checks:
        print(f"  {'ok  ' if ok else 'FAIL'} {name}: {figure}")


def write_report(path, fit, cmp, checks, per_marker, log, summary, variants, at_reserves):
    r = cmp["resultant"]
    w = []
    w.append("# Predicted against measured GH contact force: OrthoLoad patient S8R\n")
    w.append("Generated by `validation/invivo_s8r.py` (do not edit). Data: `tests/data/orthoload-s8r/` "
             "(OrthoLoad patient S8R, instrumented shoulder implant, forward flexion with 2.4 kg; CC0 1.0, "
             "DOI 10.4121/86db1d7d-13d9-4631-9c6b-1e3134a1ab38; body weight 830 N). Tolerances: issue 16.\n")
    w.append("## Checks\n")
    w.append("| check | holds | figure |\n|---|---|---|")
    for name, ok, figure in checks:
        w.append(f"| {name} | {'yes' if ok else '**no**'} | {figure} |")
    w.append("\n## The pipeline\n")
    w.append("| step | seconds | exit code |\n|---|---:|---:|")
    for cmd, s, rc in log:
        w.append(f"| `girdle {cmd.replace(str(ROOT) + '/', '')}` | {s:.2f} | {rc} |")
    w.append("\n## Subject model\n")
    for seg, s in fit["scale_factors"].items():
        w.append(f"- {seg}: x {s['factor']:.3f} ({s['from']})")
    e = fit["ellipsoid"]
    w.append(f"- rib-cage ellipsoid: centre {[round(x, 4) for x in e['centre_m']]} m, semi-axes "
             f"{[round(x, 4) for x in e['semi_axes_m']]} m (scaled model: {[round(x, 4) for x in e['scaled_semi_axes_m']]}); "
             f"{e['points']} contact-point positions, RMS {e['rms_distance_mm']:.1f} mm, largest {e['max_distance_mm']:.1f} mm")
    w.append(f"- SC joint moved {fit['sc_joint_shift_mm']:.1f} mm to the measured SC; scapula TS/AI moved up to "
             f"{fit['scapula_reshape_mm']:.1f} mm to the subject's triangle; GH: {fit['gh_centre']['source']}")
    w.append(f"- {len(fit['muscles_adjusted'])} segments recalibrated by the working-range rule over the subject's "
             "motions; marker RMS (median per frame) " f"{fit['marker_rms_mm']['base_model']:.1f} mm on the base model, "
             f"{fit['marker_rms_mm']['subject_model']:.1f} mm on the subject model")
    w.append("- median residual per marker (mm): " + ", ".join(f"{k} {v:.1f}" for k, v in per_marker.items()))
    w.append("\n## GH resultant\n")
    mp, pp = r["measured_peak"], r["predicted_peak"]
    w.append("| | measured | predicted |\n|---|---:|---:|")
    w.append(f"| peak (N) | {mp['F_N']:.0f} | {pp['F_N']:.0f} |")
    w.append(f"| time of peak (s, motion time) | {mp['time_s']:.2f} | {pp['time_s']:.2f} |")
    w.append(f"| humeral elevation at the peak (deg) | {mp['elevation_deg']:.0f} | {pp['elevation_deg']:.0f} |")
    w.append(f"\nRMSE {r['rmse_N']:.0f} N ({r['rmse_percent_of_measured_peak']:.1f} % of the measured peak), bias "
             f"{r['bias_N']:.0f} N, correlation {r['correlation']:.3f}, over {cmp['frames']['compared']} frames "
             f"(time offset {cmp['alignment']['offset_s']} s, {cmp['alignment']['method']}). The plots against time and "
             "against humeral elevation: `load_comparison.html` of the comparison (kept with `--keep DIR`).\n")
    bands = cmp.get("by_elevation", {}).get("bands", [])
    if bands:
        w.append("| humeral elevation (deg) | frames | measured (N) | predicted (N) | RMSE (N) | bias (N) | r |")
        w.append("|---|---:|---:|---:|---:|---:|---:|")
        for b in bands:
            w.append(f"| {b['from_deg']:.0f}-{b['to_deg']:.0f} | {b['n']} | {b['mean_measured_N']:.0f} | "
                     f"{b['mean_predicted_N']:.0f} | {b['rmse_N']:.0f} | {b['bias_N']:.0f} | {b['correlation']:.2f} |")
    comps = cmp.get("components", {})
    if "Fx" in comps:
        w.append("\nComponents (" + comps["frame"] + "; " + comps["signs"] + "): " + ", ".join(
            f"{k} RMSE {comps[k]['rmse_N']:.0f} N, bias {comps[k]['bias_N']:.0f} N, r {comps[k]['correlation']:.2f}"
            for k in ("Fx", "Fy", "Fz")) + ".")
    w.append("\n## Sensitivity\n")
    w.append("| solve | status | largest reserve (N m) | RMSE (% of peak) | bias (N) | r |\n|---|---|---:|---:|---:|---:|")
    rows = [("as above", summary, cmp)] + [(k, v[0], v[1]) for k, v in variants.items()]
    for label, sm, c in rows:
        w.append(f"| {label} | {sm['status']} | {sm['reserves_max']:.2f} | {c['resultant']['rmse_percent_of_measured_peak']:.1f} | "
                 f"{c['resultant']['bias_N']:.0f} | {c['resultant']['correlation']:.3f} |")
    if at_reserves:
        lo, hi = at_reserves["conoid tension (N)"]
        w.append(f"\nAt the frames with a reserve above 1 N m: the largest TS or AI contact force is "
                 f"{at_reserves['TS and AI contact force (N)']:.1f} N (the scapula presses nowhere on the rib cage), "
                 f"the conoid ligament carries {lo:.0f}-{hi:.0f} N, and at full activation are: "
                 + ", ".join(at_reserves["muscles at full activation"]) + ".")
    w.append("\n## Where and why girdle differs\n")
    w.append(DISCUSSION)
    pathlib.Path(path).write_text("\n".join(w) + "\n")


DISCUSSION = """\
- **Level.** girdle's resultant is below the measurement on average (the bias above), most in
  the 30-60 deg band while the arm rises: the measured force rises earlier and faster than the
  predicted one. The implant measures everything that loads the joint, including co-contraction
  and the capsule; a minimum-energy sharing problem recruits no muscle it does not need.
- **Phase and plateau.** The measured force peaks while the arm rises (about 86 deg) and falls
  at the top of the flexion, where the arm is held; girdle's peak comes at a similar elevation,
  and at the top its force also falls, less deeply.
- **Elevation range.** The trial's thoracohumeral elevation peaks at 113-118 deg (the landmarks
  say so; the data's description speaks of about 150 deg).
- **Reserves.** Reserves above 1 N m (checks) appear at the top of each flexion and at the
  fastest rise, where the scapular protractors (serratus anterior, pectoralis minor) and the
  clavicular deltoid are at full activation. The sensitivity table says where they come from:
  the scapulothoracic compression constraint (the rib cage may only push the scapula), not the
  GH stability constraint, and not strength alone. At those frames the scapula touches the rib
  cage with no force at either contact point and hangs from the clavicle by the conoid ligament
  (the figures under the table): with the 2.4 kg load the model's muscles cannot hold the
  scapula on the rib cage there, and the reserves carry the rest. Without that constraint no
  reserve is needed, but the resultant is further from the measurement. The conoid is a
  tension-only force element with no stiffness and no cost (models/quental2012/README.md §9),
  so the solver may load it as it pleases; removing it (tried on this trial) raises the
  reserves to 4.9 N m and the RMSE to 30 %. Tried by hand and not adopted (issue 16 notes):
  every muscle twice as strong still needs 2.44 N m (so it is the direction of the forces, not
  their size); the motion without its velocities and accelerations needs 1.6 N m over 100 frames
  of the loaded plateau (statics alone); a trapezoid ligament beside the conoid (tension-only,
  estimated attachments) lowers the reserves to 2.25 N m on 10 frames, but by carrying 2.2 kN, far
  above what a coracoclavicular ligament holds. The clavicle's axial rotation, which no landmark
  sees, follows the bone-pin curve (docs/motions.md); held at the warm start instead (the old
  behaviour) the reserves are a little lower (3.1 N m) for a clavicle that drifts 5 deg over
  the trial and stays 15 deg short of the bone pins at the top.
- **Components.** The force's direction in the glenoid frame (comparison output, `components`)
  is not part of the checks: the lateral (compressive) component agrees in sign and level, the
  anterior and superior ones do not, which can be the glenoid frame of the implant (defined by
  the prosthesis) against girdle's (Churchill et al. 2001 version and inclination on the
  scapula landmarks), or the model. At rest the measured force points about 54 deg off the
  glenoid normal, far outside the stability cone the paper's constraint imposes.
- **GH centre.** The file's GH marker is not fixed in the scapula (it moves by about 11 mm RMS
  in the AC-TS-AI frame and lies 46 mm from where the scaled model puts the joint), so the
  subject fit keeps the scaled model's centre and does not fit that marker.
"""

if __name__ == "__main__":
    main()
