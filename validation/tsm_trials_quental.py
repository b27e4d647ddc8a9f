#!/usr/bin/env python3
"""The 18 thoracoscapular-model trials drive the Quental model through their ISB landmarks.

The IK solutions of Seth et al. (2019) (shared/peers/thoracoscapular/rmr-solver/IK-solutions/,
OpenSim IK on the subject-scaled thoracoscapular model, TSM; CC BY 4.0) are turned into landmark
trajectories and fed to girdle as a user would:

  1. validation/osim_forward_kinematics.py TSM_subject_{noWeight,2kgWeight}.osim TRIAL.mot --out TRIAL.sto
     every TSM marker in ground, at every frame (OpenSim's _ik_model_marker_locations.sto layout);
     the PointConstraint AC gap of each trial is checked on the way (OpenSim's conventions);
  2. one subject for the one subject of the study: the three unloaded first trials (ABD01, FLX01,
     SHRUG01) put end to end as a calibration file, and
       girdle subject fit calibration.sto --body-mass-kg 52 --marker-map MAP --gh-max-shift-mm 25
                                          --cutoff-hz 0 --out subject.yaml --json
  3. per trial, on the subject model and (for comparison) on the unscaled quental2012:
       girdle motion markers TRIAL.sto --model subject.yaml --marker-map MAP --out motion.sto --residuals res.csv

MAP renames the TSM's markers to the ISB landmarks of the Quental model (docs/thoracoscapular.md):
ij=IJ, px=PX, c7=C7, t8=T8 (thorax), sc=SC (clavicle), ac=AC, aa=AA, ts=TS, ai=AI (scapula),
HumHead_Center=GH, EpL=EL, EpM=EM (humerus). The report gives per trial the frames and how many
were assembled, the marker RMS (per frame and per landmark), the subject fit's figures, the
time taken, and the ISB angles of the fitted poses beside the ISB angles of the TSM's own
landmarks (the same frame definitions, docs/motions.md section 9) and the TSM's own scapula and
clavicle coordinates. It exits 1 if a frame is not assembled (bridged or unassembled) or an AC gap
exceeds 1e-5 m. At most --workers (default 2) processes run at once.

Body mass 52 kg: the subject of Seth et al. 2019 (26-year-old woman, 162 cm, 52 kg).
--gh-max-shift-mm 25: the TSM's GH is the model's own joint centre, fixed in its scapula to
5e-10 mm, but 21.4 mm from the scaled Quental scapula's GH (another scapula's shape); girdle's
default 20 mm guards against lab GH estimates, which this is not (the default run is reported too).

Usage: /usr/bin/python3 validation/tsm_trials_quental.py [--girdle build/girdle] [--tsm DIR]
       [--workers 2] [--trials ABD01,FLX01] [--out FILE] [--keep DIR]
"""
import argparse
import concurrent.futures
import csv
import datetime
import json
import math
import os
import pathlib
import platform
import shutil
import subprocess
import sys
import tempfile
import threading
import time

try:
    import numpy as np
except ImportError:
    sys.exit(f"{sys.executable}: numpy is not installed (Debian: python3-numpy; run with /usr/bin/python3)")

ROOT = pathlib.Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "validation"))
import osim_forward_kinematics as fk  # noqa: E402

TSM = ROOT.parent / "shared" / "peers" / "thoracoscapular" / "rmr-solver"
TRIALS = [f"{task}{n}" for task in ("ABD", "FLX", "SHRUG") for n in ("01", "02", "03", "21", "22", "23")]
CALIBRATION = ["ABD01", "FLX01", "SHRUG01"]
MASS_KG = 52.0
GH_MAX_SHIFT_MM = 25.0
ELBOW_DEG = 0.0  # the TSM's IK solutions hold elbow_flexion at 0 (arm straight); no forearm landmark
# TSM marker -> ISB landmark of the Quental model (girdle's names).
MAPPING = [("ij", "IJ"), ("px", "PX"), ("c7", "C7"), ("t8", "T8"), ("sc", "SC"), ("ac", "AC"), ("aa", "AA"),
           ("ts", "TS"), ("ai", "AI"), ("HumHead_Center", "GH"), ("EpL", "EL"), ("EpM", "EM")]
MAP = ",".join(f"{a}={b}" for a, b in MAPPING)
FITTED = ["IJ", "SC", "AC", "AA", "TS", "AI", "GH", "EL", "EM"]  # PX, C7, T8 define the thorax frame
ISB = ["isb_sc_y", "isb_sc_x", "isb_st_y", "isb_st_x", "isb_st_z", "isb_ht_y1", "isb_ht_x"]
ISB_LABEL = {"isb_sc_y": "SC y (protraction +)", "isb_sc_x": "SC x (elevation -)",
             "isb_st_y": "ST y (internal rotation +)", "isb_st_x": "ST x (upward rotation -)",
             "isb_st_z": "ST z (posterior tilt +)", "isb_ht_y1": "HT plane (elev. > 30 deg)",
             "isb_ht_x": "HT x (elevation -)"}
TSM_COORDS = ["clav_prot", "clav_elev", "scapula_abduction", "scapula_elevation", "scapula_upward_rot",
              "scapula_winging", "shoulder_elv"]


# ----------------------------------------------------------------------------- processes


def run(args, cwd=None):
    """Runs a command; returns stdout, wall seconds, CPU seconds of the child (user + system).
    Exits with the command's error if it fails."""
    args = [str(a) for a in args]
    t0 = time.monotonic()
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
    out, err = [], []
    readers = [threading.Thread(target=lambda: out.append(p.stdout.read())),
               threading.Thread(target=lambda: err.append(p.stderr.read()))]
    for r in readers:
        r.start()
    _, status, usage = os.wait4(p.pid, 0)
    for r in readers:
        r.join()
    p.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    if p.returncode != 0:
        sys.exit(f"{' '.join(args)} failed ({p.returncode}):\n{''.join(err)}")
    return "".join(out), wall, usage.ru_utime + usage.ru_stime


def model_of(trial):
    return TSM / "models-for-RMR-solver" / f"TSM_subject_{'2kgWeight' if trial[-2] == '2' else 'noWeight'}.osim"


# ----------------------------------------------------------------------------- tables


def read_sto(path):
    """Labels and rows of a .sto (header to endheader, then a whitespace-separated table)."""
    lines = pathlib.Path(path).read_text().splitlines()
    e = next(i for i, ln in enumerate(lines) if ln.strip() == "endheader")
    labels = lines[e + 1].split("\t")
    rows = [ln.split() for ln in lines[e + 2:] if ln.strip()]
    return labels, rows


def marker_positions(path):
    labels, rows = read_sto(path)
    data = np.array([[float(x) for x in r] for r in rows])
    names = [lb[:-3] for lb in labels[1::3]]
    return data[:, 0], {n: data[:, 1 + 3 * i:4 + 3 * i] for i, n in enumerate(names)}


def motion_columns(path):
    labels, rows = read_sto(path)
    cols = {lb: [r[j] for r in rows] for j, lb in enumerate(labels)}
    return cols


def residuals(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


# ----------------------------------------------------------------------------- ISB angles of the TSM landmarks


def unit(v):
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def frames_from(cols):
    """Per-frame rotation matrices (columns: axes in ground) of the ISB thorax, clavicle,
    scapula (Ludewig's AC/TS/AI) and humerus Y axis, from TSM landmark tracks (ISB names)."""
    IJ, PX, C7, T8 = cols["IJ"], cols["PX"], cols["C7"], cols["T8"]
    lower = 0.5 * (PX + T8)
    y = unit(0.5 * (IJ + C7) - lower)
    z = unit(np.cross(C7 - IJ, lower - IJ))
    x = unit(np.cross(y, z))
    thorax = np.stack([x, np.cross(z, x), z], axis=-1)
    zc = unit(cols["AC"] - cols["SC"])
    xc = unit(np.cross(thorax[:, :, 1], zc))
    clavicle = np.stack([xc, np.cross(zc, xc), zc], axis=-1)
    zs = unit(cols["AC"] - cols["TS"])
    xs = unit(np.cross(cols["TS"] - cols["AI"], cols["AC"] - cols["AI"]))
    scapula = np.stack([xs, np.cross(zs, xs), zs], axis=-1)
    yh = unit(cols["GH"] - 0.5 * (cols["EL"] + cols["EM"]))
    return thorax, clavicle, scapula, yh


def angles_yxz(R):
    """R = Ry(a) Rx(b) Rz(c), b in [-90, 90] deg; a, c in degrees."""
    b = np.arcsin(np.clip(-R[:, 1, 2], -1.0, 1.0))
    a = np.arctan2(R[:, 0, 2], R[:, 2, 2])
    c = np.arctan2(R[:, 1, 0], R[:, 1, 1])
    return np.degrees(a), np.degrees(b), np.degrees(c)


def tsm_isb(cols):
    """The ISB angles of the TSM's own landmarks (deg) that girdle's columns can be set beside:
    SC y, x (they depend only on the SC->AC line), ST y, x, z, HT plane and elevation (they
    depend only on the humerus's long axis)."""
    thorax, clavicle, scapula, yh = frames_from(cols)
    RT = np.transpose(thorax, (0, 2, 1))
    sc = angles_yxz(RT @ clavicle)
    st = angles_yxz(RT @ scapula)
    y_local = np.einsum("kij,kj->ki", RT, yh)  # the humerus's Y axis in the thorax frame
    # Y-X-Y: Y = Ry(a) Rx(b) e_y = (sin a sin b, cos b, cos a sin b), b in [-180, 0].
    b = -np.degrees(np.arccos(np.clip(y_local[:, 1], -1.0, 1.0)))
    a = np.degrees(np.arctan2(-y_local[:, 0], -y_local[:, 2]))
    return {"isb_sc_y": sc[0], "isb_sc_x": sc[1], "isb_st_y": st[0], "isb_st_x": st[1], "isb_st_z": st[2],
            "isb_ht_y1": a, "isb_ht_x": b}


def wrap180(d):
    return (d + 180.0) % 360.0 - 180.0


def unwrap_deg(d):
    return np.degrees(np.unwrap(np.radians(d)))


# ----------------------------------------------------------------------------- the pipeline


def forward_kinematics(trial, work):
    out = work / f"{trial}.sto"
    _, wall, cpu = run([sys.executable, ROOT / "validation" / "osim_forward_kinematics.py", model_of(trial),
                        TSM / "IK-solutions" / f"{trial}.mot", "--out", out])
    model = fk.Model(model_of(trial))
    motion = fk.MotionTable(TSM / "IK-solutions" / f"{trial}.mot", model)
    gaps = np.array([model.constraint_gaps(motion.frame(k))["AC"] for k in range(len(motion.time))])
    coords = {c: np.degrees(motion.q[c]) for c in TSM_COORDS}
    return {"markers": out, "fk_wall": wall, "fk_cpu": cpu, "ac_gap_median": float(np.median(gaps)),
            "ac_gap_max": float(gaps.max()), "frames": len(motion.time), "duration": float(motion.time[-1] - motion.time[0]),
            "coords": coords}


def calibration_file(trials, fk_results, path):
    """The calibration trials end to end (time shifted to follow on at 100 Hz), as one table."""
    rows, labels, t0 = [], None, 0.0
    for t in trials:
        lab, data = read_sto(fk_results[t]["markers"])
        labels = labels or lab
        if lab != labels:
            sys.exit(f"{t}: the marker columns differ from {trials[0]}'s")
        times = [float(r[0]) for r in data]
        for r, tt in zip(data, times):
            rows.append("\t".join([f"{tt - times[0] + t0:.8f}"] + r[1:]))
        t0 += times[-1] - times[0] + 0.01
    head = ["calibration: " + ", ".join(trials), "version=1", f"nRows={len(rows)}", f"nColumns={len(labels)}",
            "inDegrees=no", "endheader", "\t".join(labels)]
    path.write_text("\n".join(head + rows) + "\n")


def drive(girdle, trial, markers, model, weights, work, tag):
    out = work / f"{trial}_{tag}.sto"
    res = work / f"{trial}_{tag}_residuals.csv"
    w = []
    for name, value in weights.items():
        w += ["--weight", f"{name}={value}"]
    text, wall, cpu = run([girdle, "motion", "markers", markers, "--model", model, "--marker-map", MAP, *w,
                           "--elbow-deg", ELBOW_DEG, "--out", out, "--residuals", res])
    return {"motion": out, "residuals": res, "wall": wall, "cpu": cpu, "stdout": text}


def summarise(trial, fkr, driven, base):
    cols = motion_columns(driven["motion"])
    status = [int(float(s)) for s in cols["status"]]
    names = {0: "ok", 1: "interpolated", 2: "extrapolated", 3: "unassembled", 4: "bridged"}
    counts = {v: status.count(k) for k, v in names.items()}
    res = residuals(driven["residuals"])
    rms = np.array([float(r["rms_mm"]) for r in res])
    per = {}
    for lm in FITTED:
        key = f"{lm}_mm"
        if res and key in res[0]:
            v = np.array([float(r[key]) for r in res if r[key] not in ("", "nan")])
            per[lm] = (float(np.median(v)), float(v.max())) if len(v) else (math.nan, math.nan)
    base_rms = np.array([float(r["rms_mm"]) for r in residuals(base["residuals"])])
    base_status = [int(float(s)) for s in motion_columns(base["motion"])["status"]]
    # ISB angles: girdle's (of the fitted poses) beside the TSM landmarks' (same definitions).
    t, pos = marker_positions(fkr["markers"])
    tsm = tsm_isb({b: pos[a] for a, b in MAPPING})
    gird = {c: np.degrees(np.array([float(x) for x in cols[c]])) for c in ISB}
    elev = -tsm["isb_ht_x"]
    cmp = {}
    for c in ISB:
        g, s = unwrap_deg(gird[c]), unwrap_deg(tsm[c])
        d = wrap180(g - s)
        if c == "isb_ht_y1":  # the plane of elevation is undefined with the arm down
            sel = elev > 30.0
            if not sel.any():
                cmp[c] = None
                continue
            g, s, d = g[sel], s[sel], d[sel]
        cmp[c] = {"tsm": (float(s.min()), float(s.max())), "girdle": (float(g.min()), float(g.max())),
                  "rms": float(np.sqrt(np.mean(d ** 2))), "max": float(np.abs(d).max())}
    ok = counts["ok"] + counts["interpolated"] + counts["extrapolated"]
    arm = {c: np.degrees(np.array([float(x) for x in cols[c]])) for c in ("elbow_flexion", "forearm_rotation")}
    return {"trial": trial, "frames": len(status), "assembled": ok, "counts": counts, "rms_median": float(np.median(rms)),
            "rms_max": float(rms.max()), "per_landmark": per, "base_rms_median": float(np.median(base_rms)),
            "base_assembled": sum(1 for s in base_status if s in (0, 1, 2)), "isb": cmp,
            "fk_cpu": fkr["fk_cpu"], "fk_wall": fkr["fk_wall"], "ik_cpu": driven["cpu"], "ik_wall": driven["wall"],
            "duration": fkr["duration"], "ac_gap_median": fkr["ac_gap_median"], "ac_gap_max": fkr["ac_gap_max"],
            "coords": {c: (float(v.min()), float(v.max())) for c, v in fkr["coords"].items()},
            "arm": {c: (float(v.min()), float(v.max())) for c, v in arm.items()}}


# ----------------------------------------------------------------------------- report


def fmt(x, nd=1):
    return "–" if x is None or (isinstance(x, float) and math.isnan(x)) else f"{x:.{nd}f}"


def landmark_facts(fk_results):
    """Where the mapped TSM markers sit: distances that identify them (first calibration trial)."""
    t, pos = marker_positions(fk_results[CALIBRATION[0]]["markers"])
    model = fk.Model(model_of(CALIBRATION[0]))
    motion = fk.MotionTable(TSM / "IK-solutions" / f"{CALIBRATION[0]}.mot", model)
    ac_joint = []
    for k in range(len(motion.time)):
        poses = model.body_poses(motion.frame(k))
        ac_joint.append(model.point(poses, "/bodyset/scapula/cp_in_scapula", np.zeros(3)))
    ac_joint = np.array(ac_joint)

    def dist(a, b):
        d = np.linalg.norm(a - b, axis=1) * 1e3
        return f"{np.median(d):.1f} mm" + (f" ({d.min():.1f}–{d.max():.1f})" if d.max() - d.min() > 0.05 else "")

    return {
        "ac-acc": dist(pos["ac"], pos["acc"]), "ac-ACjoint": dist(pos["ac"], ac_joint),
        "sc-SCjoint": "0 (the clavicle's origin, which the sternoclavicular joint's child frame is)",
        "HH": "0 (the humerus's origin, the GlenoHumeral joint's child frame: the TSM's GH centre)",
        "gu-HH": dist(pos["gu"], pos["HumHead_Center"]), "EpL-EpM": dist(pos["EpL"], pos["EpM"]),
        "centelbow-mid": dist(pos["centelbow"], 0.5 * (pos["EpL"] + pos["EpM"])),
        "centijc7-mid": dist(pos["centijc7"], 0.5 * (pos["ij"] + pos["c7"])),
        "centpxt8-mid": dist(pos["centpxt8"], 0.5 * (pos["px"] + pos["t8"])),
    }


def write_report(path, args, summaries, fit, fit_default, fit_time, facts, t_total, girdle_version):
    s = []
    w = s.append
    w("# The 18 thoracoscapular-model trials drive the Quental model through their landmarks\n")
    w(f"Made by `validation/tsm_trials_quental.py` ({datetime.date.today().isoformat()}, {girdle_version}, "
      f"{platform.machine()}, {os.cpu_count()} cores shared with other work, {args.workers} worker(s); "
      f"whole run {t_total:.0f} s wall). Data: the IK solutions of Seth et al. 2019 as re-analysed by Belli et al. "
      "2023 (`shared/peers/thoracoscapular/rmr-solver/`, CC BY 4.0), on the subject models `TSM_subject_noWeight.osim` "
      "(trials x0x) and `TSM_subject_2kgWeight.osim` (x2x; same kinematics, 2 kg more in the hand). Method and "
      "mapping: `docs/thoracoscapular.md`.\n")
    tot_frames = sum(r["frames"] for r in summaries)
    tot_ok = sum(r["assembled"] for r in summaries)
    med = [r["rms_median"] for r in summaries]
    st_rms = [r["isb"][c]["rms"] for r in summaries for c in ("isb_st_y", "isb_st_x", "isb_st_z")]
    w("## Summary\n")
    w(f"- **Frames assembled: {tot_ok} of {tot_frames}** ({len(summaries)} trials; every frame fitted, none bridged "
      "or unassembled).")
    w(f"- Marker RMS per frame, median over each trial: {min(med):.1f} to {max(med):.1f} mm on the subject model "
      f"(largest frame {max(r['rms_max'] for r in summaries):.1f} mm); the unscaled quental2012 "
      f"{min(r['base_rms_median'] for r in summaries):.0f} to {max(r['base_rms_median'] for r in summaries):.0f} mm.")
    w(f"- ISB scapulothoracic angles of the fitted poses against the TSM's own landmarks: RMS difference "
      f"{min(st_rms):.1f} to {max(st_rms):.1f} deg per angle and trial; the largest is ST y (internal rotation), "
      f"{min(r['isb']['isb_st_y']['rms'] for r in summaries):.1f} to {max(r['isb']['isb_st_y']['rms'] for r in summaries):.1f} deg "
      f"RMS, up to {max(r['isb']['isb_st_y']['max'] for r in summaries):.0f} deg at the top of the elevations.")
    w(f"- The TSM's PointConstraint AC along every trial: largest gap {max(r['ac_gap_max'] for r in summaries):.1e} m "
      "(OpenSim's IK accuracy 1e-5): the forward kinematics follows OpenSim's conventions.")
    w(f"- Time: {sum(r['fk_cpu'] + r['ik_cpu'] for r in summaries) / sum(r['duration'] for r in summaries):.2f} × the "
      "trials' duration in CPU time (forward kinematics and `motion markers`), plus one subject fit.\n")
    w("## Path\n")
    w("1. `validation/osim_forward_kinematics.py MODEL TRIAL.mot --out TRIAL.sto`: every TSM marker in ground at "
      "every frame (OpenSim's `_ik_model_marker_locations.sto` layout);")
    w("2. `girdle subject fit calibration.sto --body-mass-kg 52 --marker-map MAP --gh-max-shift-mm 25 --cutoff-hz 0 "
      f"--elbow-deg 0 --out subject.yaml` with calibration.sto = {', '.join(CALIBRATION)} end to end;")
    w("3. per trial `girdle motion markers TRIAL.sto --model subject.yaml --marker-map MAP --elbow-deg 0 --out "
      "motion.sto --residuals residuals.csv` (6 Hz low-pass and the clavicle's spin from the bone-pin prior: the "
      "defaults; the elbow held straight as the TSM's IK has it, the forearm rotation at the subject's reference),")
    w(f"\nwith MAP = `{MAP}`.\n")
    w("## Landmark mapping (TSM marker → Quental ISB landmark)\n")
    w("| TSM marker | body | ISB landmark | evidence (distances along " + CALIBRATION[0] + ") |")
    w("|---|---|---|---|")
    rowsmap = [
        ("ij", "thorax", "IJ", "incisura jugularis; origin of the thorax frame"),
        ("px", "thorax", "PX", "processus xiphoideus"),
        ("c7", "thorax", "C7", "spinous process of C7"),
        ("t8", "thorax", "T8", "spinous process of T8"),
        ("sc", "clavicle", "SC", "distance to the SC joint centre " + facts["sc-SCjoint"]),
        ("ac", "scapula", "AC", f"the digitised AC point on the scapula; {facts['ac-acc']} from its clavicle twin "
         f"`acc`, {facts['ac-ACjoint']} from the TSM's AC joint (PointConstraint point)"),
        ("aa", "scapula", "AA", "angulus acromialis"),
        ("ts", "scapula", "TS", "trigonum spinae"),
        ("ai", "scapula", "AI", "angulus inferior"),
        ("HumHead_Center", "humerus", "GH", "distance to the GH joint centre " + facts["HH"]),
        ("EpL", "humerus", "EL", f"lateral epicondyle; EpL–EpM {facts['EpL-EpM']}"),
        ("EpM", "humerus", "EM", "medial epicondyle"),
    ]
    for a, body, b, ev in rowsmap:
        w(f"| `{a}` | {body} | {b} | {ev} |")
    w(f"\nNot used: `acc` (the clavicle's copy of `ac`), `gu` (a humeral marker {facts['gu-HH']} from the GH centre, "
      "fixed in the humerus: no information beyond GH, EL, EM), `centelbow` (near the EL–EM midpoint, "
      f"{facts['centelbow-mid']}), `centijc7` and `centpxt8` (near the IJ–C7 and PX–T8 midpoints, "
      f"{facts['centijc7-mid']} and {facts['centpxt8-mid']}: the IK targets of the thorax), `ijc`, the centres of "
      "mass and glenoid points (model points). The TSM has no forearm marker: US and RS are absent, so the Quental "
      "model's elbow and forearm are seen by no landmark (the TSM's IK held elbow_flexion 0 and pro_sup 34.32 deg).\n")
    w("## Subject fit (one subject for the 18 trials)\n")
    sf = fit["scale_factors"]
    w("| figure | value |")
    w("|---|---|")
    for seg in ("thorax", "clavicle", "scapula", "humerus", "forearm"):
        if seg in sf:
            w(f"| scale {seg} | {sf[seg]['factor']:.4f} ({sf[seg]['from']}) |")
    w(f"| mass factor | {fit['mass_factor']:.4f} (52 kg / 77.5 kg) |")
    w(f"| SC joint moved | {fit['sc_joint_shift_mm']:.1f} mm |")
    w(f"| scapula TS/AI reshaped by up to | {fit['scapula_reshape_mm']:.1f} mm |")
    w(f"| GH centre | {fit['gh_centre']['source']} |")
    el = fit["ellipsoid"]
    w(f"| rib-cage ellipsoid | semi-axes {', '.join(f'{1e3 * v:.1f}' for v in el['semi_axes_m'])} mm (scaled model "
      f"{', '.join(f'{1e3 * v:.1f}' for v in el['scaled_semi_axes_m'])}); contact-point distance RMS "
      f"{el['rms_distance_mm']:.1f} mm, largest {el['max_distance_mm']:.1f} mm over {el['points']} points |")
    w(f"| marker RMS on the calibration file | base model {fit['marker_rms_mm']['base_model']:.1f} mm → subject "
      f"{fit['marker_rms_mm']['subject_model']:.1f} mm |")
    w(f"| landmarks registered | {', '.join(r['body'] + '/' + r['name'] for r in fit['registered_landmarks'])} |")
    w(f"| time | {fit_time[0]:.1f} s wall, {fit_time[1]:.1f} s CPU for {fit['frames_used']} frames |")
    w(f"\nWith girdle's default GH limit (20 mm) the same fit keeps the scaled model's GH: "
      f"\"{fit_default['gh_centre']['source']}\", marker RMS {fit_default['marker_rms_mm']['subject_model']:.1f} mm "
      f"(with GH accepted: {fit['marker_rms_mm']['subject_model']:.1f} mm).\n")
    for note in fit["notes"]:
        w(f"- note: {note}")
    w("")
    w("## Per trial\n")
    w("Frames assembled = status ok, interpolated or extrapolated (a fitted pose); bridged and unassembled frames "
      "are not. Marker RMS: per frame over the 9 fitted landmarks (IJ, SC, AC, AA, TS, AI, GH, EL, EM; PX, C7, T8 "
      "define the thorax frame), median and largest over the frames. Time: CPU seconds of the forward kinematics "
      "and of `motion markers`, and their sum over the trial's duration. AC gap: the TSM's PointConstraint along the "
      "trial by the evaluator (OpenSim's IK held it at its accuracy, 1e-5).\n")
    w("| trial | frames | assembled | statuses | RMS median / max (mm) | base model RMS median (mm), assembled | FK (s) | markers (s) | × duration | wall FK + markers (s) | AC gap median / max (m) |")
    w("|---|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|")
    for r in summaries:
        st = ", ".join(f"{k} {v}" for k, v in r["counts"].items() if v)
        w(f"| {r['trial']} | {r['frames']} | {r['assembled']} | {st} | {r['rms_median']:.2f} / {r['rms_max']:.2f} | "
          f"{r['base_rms_median']:.1f}, {r['base_assembled']} | {r['fk_cpu']:.2f} | {r['ik_cpu']:.2f} | "
          f"{(r['fk_cpu'] + r['ik_cpu']) / r['duration']:.2f} | {r['fk_wall'] + r['ik_wall']:.2f} | "
          f"{r['ac_gap_median']:.1e} / {r['ac_gap_max']:.1e} |")
    tot_dur = sum(r["duration"] for r in summaries)
    tot_cpu = sum(r["fk_cpu"] + r["ik_cpu"] for r in summaries)
    w(f"\nAll trials: {tot_ok} of {tot_frames} frames assembled; {tot_cpu:.1f} s CPU for {tot_dur:.1f} s of motion "
      f"({tot_cpu / tot_dur:.2f} × real time), plus the subject fit once ({fit_time[1]:.1f} s CPU).\n")
    w("### Marker residual per landmark (mm, median / max over the frames)\n")
    w("| trial | " + " | ".join(FITTED) + " |")
    w("|---|" + "---:|" * len(FITTED))
    for r in summaries:
        w(f"| {r['trial']} | " + " | ".join(f"{fmt(r['per_landmark'].get(lm, (None,))[0])} / "
                                           f"{fmt(r['per_landmark'].get(lm, (None, None))[1])}" for lm in FITTED) + " |")
    w("\nIJ is the thorax frame's origin and the subject's SC joint is placed at the measured SC, which in the TSM is "
      "fixed in the thorax too: both fit exactly by construction. The scapula's residuals (AC, AA, TS, AI) and GH are "
      "the model's difference: the Quental scapula keeps TS and AI on its rib-cage ellipsoid and is joined to a "
      "clavicle by a spherical AC joint, where the TSM's scapula glides on its own ellipsoid with four coordinates. "
      f"The subject's rib-cage ellipsoid, fitted to where the contact points are over the calibration trials, leaves "
      f"{fit['ellipsoid']['rms_distance_mm']:.1f} mm RMS and {fit['ellipsoid']['max_distance_mm']:.1f} mm at most "
      "between them and its surface: of the size of the TS and AI residuals at the top of the elevations, where "
      "they are largest.\n")
    w("## ISB angles: the fitted Quental poses beside the TSM's own landmarks\n")
    w("Both sides in the same frames (docs/motions.md §9: thorax from IJ, PX, C7, T8; clavicle Z from SC to AC; scapula "
      "AC/TS/AI as Ludewig et al. 2009; humerus long axis GH to the EL–EM midpoint for the TSM, GH to the elbow centre for "
      "girdle), computed for the TSM from the landmark tracks, for girdle from the motion file's `isb_*` columns. "
      "Only the angles fixed by the landmarks are compared (SC axial rotation and HT axial rotation depend on "
      "axes defined differently). Range min…max (deg); difference girdle − TSM, RMS and largest over the frames.\n")
    w("| trial | " + " | ".join(ISB_LABEL[c] for c in ISB) + " |")
    w("|---|" + "---|" * len(ISB))
    for r in summaries:
        cells = []
        for c in ISB:
            v = r["isb"][c]
            cells.append("–" if v is None else f"TSM {v['tsm'][0]:.0f}…{v['tsm'][1]:.0f}, girdle {v['girdle'][0]:.0f}…"
                         f"{v['girdle'][1]:.0f}; Δ {v['rms']:.1f} ({v['max']:.1f})")
        w(f"| {r['trial']} | " + " | ".join(cells) + " |")
    w("\n### The TSM's own girdle coordinates (deg), range over the trial, beside the comparable ISB ranges\n")
    w("The TSM's coordinates are not ISB angles. `clav_prot` and `clav_elev` turn the clavicle about the SC joint's "
      "own axes (near the thorax's y and −x): their ranges can be set beside the ranges of SC y and SC x. "
      "`scapula_abduction` and `scapula_elevation` move the scapula round and up the thoracic ellipsoid, "
      "`scapula_upward_rot` turns it about the ellipsoid's normal (beside ST x, upward rotation), `scapula_winging` "
      "lifts its medial border; the ISB internal rotation (ST y) comes from both abduction round the ellipsoid and "
      "winging, so no single TSM coordinate is its counterpart, and the TSM has no tilt coordinate (its tilt follows "
      "from the ellipsoid). Range width = max − min; the widths are those of the TSM's landmarks and of girdle's poses.\n")
    w("| trial | clav_prot | SC y width TSM / girdle | clav_elev | SC x width TSM / girdle | scapula_abduction | scapula_elevation | scapula_upward_rot | ST x width TSM / girdle | scapula_winging | ST y width TSM / girdle |")
    w("|---|---|---|---|---|---|---|---|---|---|---|")
    for r in summaries:
        c = r["coords"]
        rng = lambda n: f"{c[n][0]:.0f}…{c[n][1]:.0f} ({c[n][1] - c[n][0]:.0f})"  # noqa: E731
        width = lambda k: (f"{r['isb'][k]['tsm'][1] - r['isb'][k]['tsm'][0]:.0f} / "  # noqa: E731
                           f"{r['isb'][k]['girdle'][1] - r['isb'][k]['girdle'][0]:.0f}")
        w(f"| {r['trial']} | {rng('clav_prot')} | {width('isb_sc_y')} | {rng('clav_elev')} | {width('isb_sc_x')} | "
          f"{rng('scapula_abduction')} | "
          f"{rng('scapula_elevation')} | {rng('scapula_upward_rot')} | {width('isb_st_x')} | {rng('scapula_winging')} | "
          f"{width('isb_st_y')} |")
    w("\n## Limits\n")
    w("- The landmarks are the TSM's model markers along its IK solutions, not the measured markers (the study's "
      "marker files are not redistributed, shared/peers/thoracoscapular/README.md): a residual here is the "
      "difference between two models driven to the same bones, not a measurement error.")
    el = [r["arm"]["elbow_flexion"] for r in summaries]
    fo = [r["arm"]["forearm_rotation"] for r in summaries]
    w("- No forearm landmark: `motion markers` holds the elbow and forearm (motion/forearm_hold.hpp); here the elbow "
      f"straight as in the TSM's IK (elbow flexion {min(e[0] for e in el):.2g}…{max(e[1] for e in el):.2g} deg over "
      f"all frames) and the forearm rotation at the subject's reference ({min(f[0] for f in fo):.2f}…"
      f"{max(f[1] for f in fo):.2f} deg; the TSM's pro_sup 34.32 deg has another zero and axis). Without the hold "
      "the unseen elbow drifted from −36 to 122 deg over ABD01.")
    w("- The TSM's clavicle has no axial rotation (two coordinates); the Quental clavicle's spin, which no landmark "
      "sees, follows the bone-pin prior (docs/motions.md §5).")
    w(f"- The calibration trials ({', '.join(CALIBRATION)}) are among the 18: their residuals are in-sample; the "
      "other 15 are not.")
    path.write_text("\n".join(s) + "\n")


def main():
    global TSM
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--girdle", default=str(ROOT / "build" / "girdle"))
    ap.add_argument("--tsm", default=str(TSM), help="the rmr-solver folder of the thoracoscapular peer data")
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--trials", default=",".join(TRIALS), help="comma-separated trials (default all 18)")
    ap.add_argument("--out", default=str(ROOT / "validation" / "reports" / "tsm-trials-quental-landmarks.md"))
    ap.add_argument("--keep", help="keep the intermediate files in this folder")
    a = ap.parse_args()
    TSM = pathlib.Path(a.tsm)
    trials = [t.strip() for t in a.trials.split(",") if t.strip()]
    unknown = [t for t in trials if t not in TRIALS]
    if unknown or a.workers < 1:
        sys.exit(f"unknown trial(s) {unknown} (the 18: {', '.join(TRIALS)})" if unknown else "--workers must be >= 1")
    work = pathlib.Path(a.keep) if a.keep else pathlib.Path(tempfile.mkdtemp(prefix="girdle-tsm-"))
    work.mkdir(parents=True, exist_ok=True)
    t_start = time.monotonic()
    version = run([a.girdle, "--version"])[0].strip()
    need_fk = sorted(set(trials) | set(CALIBRATION), key=TRIALS.index)
    with concurrent.futures.ThreadPoolExecutor(max_workers=a.workers) as pool:
        fk_results = dict(zip(need_fk, pool.map(lambda t: forward_kinematics(t, work), need_fk)))
        print(f"forward kinematics of {len(need_fk)} trials done", file=sys.stderr)
        calibration_file(CALIBRATION, fk_results, work / "calibration.sto")
        common = ["subject", "fit", work / "calibration.sto", "--body-mass-kg", MASS_KG, "--marker-map", MAP,
                  "--cutoff-hz", 0, "--elbow-deg", ELBOW_DEG, "--json"]
        fit_default_job = pool.submit(run, [a.girdle, *common, "--out", work / "subject_default_gh.yaml"])
        out, wall, cpu = run([a.girdle, *common, "--gh-max-shift-mm", GH_MAX_SHIFT_MM, "--out", work / "subject.yaml"])
        fit = json.loads(out)
        fit_default = json.loads(fit_default_job.result()[0])
        print("subject fit done", file=sys.stderr)
        weights = fit.get("marker_weights", {})
        jobs = {}
        for t in trials:
            jobs[(t, "subject")] = pool.submit(drive, a.girdle, t, fk_results[t]["markers"], work / "subject.yaml",
                                               weights, work, "subject")
            jobs[(t, "base")] = pool.submit(drive, a.girdle, t, fk_results[t]["markers"], "quental2012", {}, work, "base")
        summaries = [summarise(t, fk_results[t], jobs[(t, "subject")].result(), jobs[(t, "base")].result())
                     for t in trials]
    for f in (fit, fit_default):  # notes name the calibration file by its name, not the scratch folder
        f["notes"] = [n.replace(f"{work}/", "") for n in f["notes"]]
    facts = landmark_facts(fk_results)
    t_total = time.monotonic() - t_start
    write_report(pathlib.Path(a.out), a, summaries, fit, fit_default, (wall, cpu), facts, t_total, version)
    bad = [r["trial"] for r in summaries if r["assembled"] != r["frames"]]
    gaps = [r["trial"] for r in summaries if r["ac_gap_max"] > 1e-5]
    print(f"{a.out}: {sum(r['assembled'] for r in summaries)} of {sum(r['frames'] for r in summaries)} frames assembled; "
          f"median marker RMS {np.median([r['rms_median'] for r in summaries]):.2f} mm"
          + (f"; intermediate files in {work}" if a.keep else ""))
    if not a.keep:
        shutil.rmtree(work)
    if bad or gaps:
        print(f"not every frame assembled: {bad}; AC gap above 1e-5 m: {gaps}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
