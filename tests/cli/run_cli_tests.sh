#!/usr/bin/env bash
# Tests of the girdle command through its real binary: usage: run_cli_tests.sh GIRDLE SRC_DIR
set -uo pipefail
girdle=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# model check --json on the built-in model: the paper's counts and an assembled reference pose.
if "$girdle" model check quental2012 --json >"$tmp/check.json"; then
  python3 - "$tmp/check.json" <<'PY' || fail "model check --json values"
import json, sys
j = json.load(open(sys.argv[1]))
for key in ("bodies", "coordinates", "constraints", "dof", "reference_residual_m"):
    assert key in j, key
# The paper's 40 constraints and 9 dof; the conoid ligament is a force element, not a constraint.
assert (j["bodies"], j["coordinates"], j["constraints"], j["dof"]) == (7, 49, 40, 9), j
assert j["force_element_rows"] == 1 and j["force_elements"] == ["CONOID"], j
assert 0 <= j["reference_residual_m"] < 5e-5, j["reference_residual_m"]
assert j["jacobian_rank"] == 33, j["jacobian_rank"]
PY
else
  fail "model check quental2012 --json exited non-zero"
fi
# The paper's form as printed is a named configuration with the same counts and no ligament.
"$girdle" model check quental2012-paper --json >"$tmp/check_paper.json" || fail "model check quental2012-paper exited non-zero"
python3 - "$tmp/check_paper.json" <<'PY' || fail "model check quental2012-paper values"
import json, sys
j = json.load(open(sys.argv[1]))
assert (j["model"], j["constraints"], j["dof"], j["force_element_rows"]) == ("quental2012-paper", 40, 9, 0), j
PY
"$girdle" model check | grep -q "force elements         1  (CONOID" || fail "text output lacks the force-element line"

# The model file itself gives the same answer as the built-in copy.
"$girdle" model check "$src/models/quental2012.yaml" --json >"$tmp/file.json" || fail "model check FILE"
cmp -s <(grep -v '"model"' "$tmp/check.json") <(grep -v '"model"' "$tmp/file.json") || fail "file and built-in model differ"

# An OpenSim model file: arm26 has 2 bodies, 2 pins (10 rows) and 2 degrees of freedom.
if "$girdle" model check "$src/tests/data/opensim-arm26/arm26.osim" --json >"$tmp/osim.json"; then
  python3 - "$tmp/osim.json" <<'PY' || fail "model check arm26.osim values"
import json, sys
j = json.load(open(sys.argv[1]))
assert (j["bodies"], j["dof"]) == (2, 2), j
assert 0 <= j["reference_residual_m"] < 1e-12, j["reference_residual_m"]
PY
else
  fail "model check arm26.osim exited non-zero"
fi
# An unsupported OpenSim joint: exit code 2 and a message naming the joint and its line.
sed 's/CustomJoint/UniversalJoint/g' "$src/tests/data/opensim-arm26/arm26.osim" >"$tmp/bad.osim"
"$girdle" model check "$tmp/bad.osim" 2>"$tmp/osim_err.txt"
rc=$?
[ "$rc" -eq 2 ] || fail "bad .osim: exit code $rc, expected 2"
grep -q "line 176: UniversalJoint r_shoulder.*not supported" "$tmp/osim_err.txt" || fail "bad .osim: message: $(cat "$tmp/osim_err.txt")"

# Human-readable output names the counts.
"$girdle" model check | grep -q "degrees of freedom     9" || fail "text output lacks the dof line"

# A broken model: exit code 2 and a message with the element, field and line.
sed 's/mass_kg: 0.94898/mass_kg: -0.94898/' "$src/models/quental2012.yaml" >"$tmp/bad.yaml"
grep -q "mass_kg: -0.94898" "$tmp/bad.yaml" || fail "test setup: the scapula mass line was not found"
"$girdle" model check "$tmp/bad.yaml" 2>"$tmp/err.txt"
rc=$?
[ "$rc" -eq 2 ] || fail "bad model: exit code $rc, expected 2"
line=$(grep -n "mass_kg: -0.94898" "$tmp/bad.yaml" | cut -d: -f1)
grep -q "Scapula" "$tmp/err.txt" || fail "bad model: error does not name the body: $(cat "$tmp/err.txt")"
grep -q "mass" "$tmp/err.txt" || fail "bad model: error does not name the field"
grep -q "line $line" "$tmp/err.txt" || fail "bad model: error does not give line $line: $(cat "$tmp/err.txt")"

# A missing file is an error too, not a crash.
"$girdle" model check "$tmp/none.yaml" 2>/dev/null
[ $? -eq 2 ] || fail "missing model file should exit with 2"

# The default abduction: generated, written, read back with the same frames and residuals.
if "$girdle" motion abduction --out "$tmp/abd.sto" >"$tmp/gen.txt"; then
  "$girdle" motion check "$tmp/abd.sto" >"$tmp/chk.txt" || fail "motion check of the written abduction"
  grep -q "frames *141" "$tmp/chk.txt" || fail "abduction should have 141 frames: $(grep frames "$tmp/chk.txt")"
  grep -q "ok 141" "$tmp/chk.txt" || fail "every abduction frame should be ok"
  python3 - "$tmp/chk.txt" <<'PY' || fail "abduction residuals too large"
import re, sys
t = open(sys.argv[1]).read()
phi = float(re.search(r"max \|Phi\| +([0-9.eE+-]+)", t).group(1))
assert phi < 1e-9, phi
PY
  # The ISB angles: written as columns (rad) and their ranges printed (deg); HT elevation is
  # negative and ends at minus the humeral elevation (109 deg).
  grep -q "ISB angles" "$tmp/chk.txt" || fail "motion check should print the ISB angle ranges"
  grep -m1 -A1 endheader "$tmp/abd.sto" | tail -1 | tr '\t' '\n' | grep -qx isb_gh_y2 ||
    fail "the motion file has no ISB angle columns"
  python3 - "$tmp/chk.txt" <<'PY' || fail "ISB HT elevation range: $(grep isb_ht_x "$tmp/chk.txt")"
import re, sys
t = open(sys.argv[1]).read()
assert all(n in t for n in ("isb_sc_y", "isb_ac_z", "isb_st_x", "isb_ht_y1", "isb_gh_y2")), t
m = re.search(r"isb_ht_x +(\S+) to (\S+) \(first frame (\S+), last (\S+)\)", t)
assert m, t
assert abs(float(m.group(4)) + 109.0) < 0.1, m.group(0)
PY
else
  fail "motion abduction exited non-zero"
fi
# The rhythm: the description names it; an unknown one is refused with the choices; solve
# refuses --rhythm with a motion file (it applies to the built-in abduction only).
"$girdle" motion abduction --rhythm degroot2001 --duration 1 --rate 5 --out "$tmp/abd_dg.sto" >/dev/null ||
  fail "motion abduction --rhythm degroot2001 exited non-zero"
grep -q "description=.*de Groot & Brand 2001" "$tmp/abd_dg.sto" || fail "--rhythm degroot2001 not in the description"
grep -q "description=.*Ludewig et al. 2009" "$tmp/abd.sto" || fail "the default rhythm is not the bone-pin one"
"$girdle" motion abduction --rhythm inman --out "$tmp/x.sto" >/dev/null 2>"$tmp/rhythm_err.txt" &&
  fail "an unknown rhythm should be refused"
grep -q "unknown shoulder rhythm 'inman' (ludewig2009.*degroot2001" "$tmp/rhythm_err.txt" ||
  fail "unknown rhythm message: $(cat "$tmp/rhythm_err.txt")"
"$girdle" solve --motion "$tmp/abd_dg.sto" --rhythm degroot2001 --out "$tmp/rh" --quiet 2>"$tmp/rhythm_err2.txt" &&
  fail "solve --rhythm with a motion file should be refused"
grep -q "\-\-rhythm: applies to the built-in abduction only" "$tmp/rhythm_err2.txt" ||
  fail "solve --rhythm message: $(cat "$tmp/rhythm_err2.txt")"
# A motion file with a NaN is reported with its row, not crashed on.
awk 'NR==1,/endheader/ {print; next} {if (!done) {$2="nan"; done=1}; print}' OFS='\t' "$tmp/abd.sto" >"$tmp/nan.sto"
"$girdle" motion check "$tmp/nan.sto" >"$tmp/nan.txt" 2>&1
grep -qi "nan" "$tmp/nan.txt" || fail "a NaN in a motion file is not reported: $(head -3 "$tmp/nan.txt")"

# girdle paths: every segment at every frame of the default abduction, as .sto and CSV.
if "$girdle" paths --motion abduction --out "$tmp/paths" >"$tmp/paths.txt"; then
  grep -q "37 segments of 21 muscles" "$tmp/paths.txt" || fail "paths: summary lacks the counts"
  grep -q "OUTSIDE" "$tmp/paths.txt" && fail "paths: a segment leaves 0.5-1.6 over the abduction"
  python3 - "$tmp/paths.sto" "$tmp/paths.csv" <<'PY' || fail "paths: output files"
import csv, sys
lines = open(sys.argv[1]).read().splitlines()
end = lines.index("endheader")
labels = lines[end + 1].split("\t")
rows = [l.split("\t") for l in lines[end + 2:] if l.strip()]
assert len(labels) == 1 + 4 * 37 and labels[1] == "SBCL_length_m" and labels[-1] == "PRNT_status", labels[:3]
assert len(rows) == 141, len(rows)
table = list(csv.DictReader(open(sys.argv[2])))
assert len(table) == 141 and table[0]["frame_status"] == "ok"
for seg in ("DLTa", "INFR", "LTDt"):
    l = [float(r[seg + "_norm_fibre_length"]) for r in table]
    assert 0.5 <= min(l) and max(l) <= 1.6, (seg, min(l), max(l))
    assert all(r[seg + "_status"] in ("no_contact", "wrapped") for r in table), seg
    assert abs(float(rows[70][labels.index(seg + "_length_m")]) - float(table[70][seg + "_length_m"])) < 1e-9
PY
  # The same motion from a motion file gives the same table.
  "$girdle" paths --motion "$tmp/abd.sto" --out "$tmp/paths_file" --format csv >/dev/null || fail "paths --motion FILE"
  cmp -s "$tmp/paths.csv" "$tmp/paths_file.csv" || fail "paths: abduction and its motion file differ"
else
  fail "paths --motion abduction exited non-zero"
fi
"$girdle" paths --motion sweep --out "$tmp/sweep" --format sto >/dev/null || fail "paths --motion sweep"
[ -s "$tmp/sweep.sto" ] && [ ! -e "$tmp/sweep.csv" ] || fail "paths --format sto should write the .sto only"
"$girdle" paths --motion nonsense --out "$tmp/x" 2>"$tmp/err.txt" && fail "paths: an unknown motion should fail"
grep -q "abduction" "$tmp/err.txt" || fail "paths: the error should list the motions: $(cat "$tmp/err.txt")"

# Stage 2 of the model's regeneration reproduces the committed lengths file byte for byte.
"$girdle" model reference-lengths quental2012 --out "$tmp/lengths.csv" >/dev/null || fail "model reference-lengths"
cmp -s "$tmp/lengths.csv" "$src/models/quental2012/source/reference_path_lengths.csv" ||
  fail "model reference-lengths differs from models/quental2012/source/reference_path_lengths.csv (regenerate, README section 7)"
# ... and the committed model is what the generator writes from its inputs.
python3 "$src/scripts/make_quental2012_model.py" --check >/dev/null || fail "models/quental2012.yaml is out of date"

# solve: the default abduction end to end; the summary has the documented keys and the files exist.
if "$girdle" solve --out "$tmp/solve" --json >"$tmp/solve.json"; then
  python3 - "$tmp/solve.json" <<'PY' || fail "solve --json values"
import json, sys
j = json.load(open(sys.argv[1]))
for key in ("status", "frames", "variables", "equality_constraints", "inequality_constraints", "objective",
            "max_equation_residual", "min_gh_stability_margin", "min_st_compression_N", "solve_seconds",
            "peak_muscle_force_N", "peak_reaction_BW", "body_weight_N", "reserves_max"):
    assert key in j, key
assert j["status"] == "optimal" and j["frames"] == 141, (j["status"], j["frames"])
assert j["variables"] == 141 * (37 + 34 + 15), j["variables"]
assert j["max_equation_residual"] < 1e-6, j["max_equation_residual"]
assert j["min_gh_stability_margin"] > -1e-7 and j["min_st_compression_N"] > -1e-6
assert len(j["peak_muscle_force_N"]) == 37 and "GH" in j["peak_reaction_BW"]
PY
else
  fail "solve (default abduction) exited non-zero"
fi
for f in activations forces forces_active forces_passive muscle_lengths muscle_velocities frames reactions_N reactions_BW \
         reactions_body_frame reserves; do
  [ -s "$tmp/solve/$f.sto" ] && [ -s "$tmp/solve/$f.csv" ] || fail "solve did not write $f.sto and $f.csv"
done
python3 - "$tmp/solve/muscle_work.csv" "$tmp/solve/summary.json" <<'PY' || fail "muscle_work.csv"
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
work = json.load(open(sys.argv[2]))["muscle_work_J"]
assert len(rows) == 37 and rows[0].keys() == {"segment", "muscle", "positive_J", "negative_J", "net_J"}
for r in rows:
    p, n, net = float(r["positive_J"]), float(r["negative_J"]), float(r["net_J"])
    assert p >= 0 >= n and abs(p + n - net) < 1e-8, r
    assert abs(work[r["segment"]]["net"] - net) < 1e-8 * max(1, abs(net)), r
PY
cmp -s <(python3 -m json.tool "$tmp/solve/summary.json") <(python3 -m json.tool "$tmp/solve.json") || fail "summary.json differs from --json"
# emg onoff on a synthesised recording with known bursts; emg compare against the solve above.
python3 - "$tmp/emg.csv" <<'PY'
import random, sys
random.seed(3)
bursts = {"Deltoid": [(1.0, 6.9)], "Pectoralis": []}
with open(sys.argv[1], "w") as f:
    f.write("time," + ",".join(bursts) + "\n")
    for i in range(7001):
        t = i / 1000
        row = [0.05 + random.gauss(0, 0.3 if any(a <= t <= b for a, b in v) else 0.01) for v in bursts.values()]
        f.write(f"{t:.3f}," + ",".join(f"{x:.6f}" for x in row) + "\n")
PY
if "$girdle" emg onoff "$tmp/emg.csv" --out "$tmp/emg" --json >"$tmp/onoff.json"; then
  python3 - "$tmp/onoff.json" <<'PY' || fail "emg onoff --json values"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["Pectoralis"] == [], j["Pectoralis"]
(on, off), = j["Deltoid"]
assert abs(on - 1.0) < 0.1 and abs(off - 6.9) < 0.1, (on, off)
PY
else
  fail "emg onoff exited non-zero"
fi
[ -s "$tmp/emg/envelopes.sto" ] && [ -s "$tmp/emg/onoff.json" ] || fail "emg onoff --out did not write its files"
printf 'Deltoid: DLTa, DLTc, DLTs\nPectoralis: PMJc, PMJs, PMJr\n' >"$tmp/map.txt"
"$girdle" emg compare "$tmp/solve" "$tmp/emg.csv" --map "$tmp/map.txt" --json >"$tmp/cmp.json" || fail "emg compare exited non-zero"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert 0 <= j['Deltoid']['agreement'] <= 1 and j['Pectoralis']['segments'] == ['PMJc','PMJs','PMJr'], j" "$tmp/cmp.json" || fail "emg compare --json values"
printf 'Deltoid DLTa\n' >"$tmp/badmap.txt"
"$girdle" emg compare "$tmp/solve" "$tmp/emg.csv" --map "$tmp/badmap.txt" 2>"$tmp/err.txt" && fail "emg compare: a bad map should fail"
grep -q "line 1" "$tmp/err.txt" || fail "emg compare: the map error should name the line: $(cat "$tmp/err.txt")"

# report: solve wrote report.html by default; every section has its plots, one <svg> per
# figure, no NaN in any coordinate; with emg_compare.json (written above) the EMG section too.
check_report() {
  python3 - "$1" "$2" <<'PY'
import re, sys
html = open(sys.argv[1], encoding="utf-8").read()
want_emg = sys.argv[2] == "emg"
sections = dict(re.findall(r'<section id="([a-z]+)">(.*?)</section>', html, re.S))
expected = {"summary": 0, "activations": 21, "forces": 21, "elevation": 42, "work": 1, "reactions": 7, "glenoid": 3,
            "scapulothoracic": 1, "reserves": 5, "diagnostics": 2}
if want_emg: expected["emg"] = 1
for name, n in expected.items():
    assert name in sections, "missing section " + name
    got = sections[name].count("<svg")
    assert got == n, f"{name}: {got} svg, expected {n}"
    assert sections[name].count("<figure>") == n, name
assert ("emg" in sections) == want_emg, "emg section presence"
assert html.count("<svg") == html.count("</svg>") == sum(expected.values())
for a in re.findall(r'\b(?:x1|y1|x2|y2|x|y|cx|cy|width|height|points)="([^"]*)"', html):
    for v in re.split(r"[ ,]+", a.strip()):
        float(v)  # raises on nan, inf, empty
assert "NaN" not in html and not re.search(r'="[^"]*nan', html), "NaN in the report"
for joint in ("SC", "AC", "GH", "HU", "RU", "TS_proj", "AI_proj"):
    assert f">{joint} reaction<" in html, joint
assert "activation (–)" in html and "force (N)" in html and "|force| (% body weight)" in html
assert "Deltoid (3 segments)" in html, "plots grouped by muscle"
assert "141 of 141 frames optimal and within tolerance" in sections["diagnostics"], "per-frame diagnostics"
assert "<th>Ipopt's linear solver</th><td>schur</td>" in sections["summary"], "linear solver named"
assert sections["elevation"].count("humeral elevation (°)") == 42, "plots over the humeral elevation"
work = sections["work"]
assert work.count(" J</text>") == 37, "one net-work label per segment"
assert ">DLTa</text>" in work and 'fill="#0072B2"' in work, "positive work bars"
PY
}
[ -s "$tmp/solve/report.html" ] || fail "solve did not write report.html"
[ -s "$tmp/solve/gh_stability.csv" ] && [ -s "$tmp/solve/gh_stability.sto" ] || fail "solve did not write gh_stability.csv/.sto"
head -1 "$tmp/solve/gh_stability.csv" | grep -q "^time,compression_N,shear_N,ratio_e0,ratio_e90,direction_deg,limit,margin,utilisation,glenoid_Fx_anterior_N,glenoid_Fy_superior_N,glenoid_Fz_lateral_N,glenoid_force_angle_deg$" ||
  fail "gh_stability.csv header: $(head -1 "$tmp/solve/gh_stability.csv")"
python3 - "$tmp/solve/gh_stability.csv" "$tmp/solve/summary.json" "$tmp/solve/reactions_N.csv" <<'PY' || fail "gh_stability.csv values"
import csv, json, math, sys
rows = list(csv.DictReader(open(sys.argv[1])))
s = json.load(open(sys.argv[2]))
# The head's load on the glenoid in the glenoid frame (X anterior, Y superior, Z lateral) is minus the
# GH reaction: its size is |GH_f|, Z is minus the compression, X-Y the shear, the angle atan(shear/c).
reactions = list(csv.DictReader(open(sys.argv[3])))
g = s["glenoid_frame"]
assert g["version_deg"] == 1.23 and g["inclination_deg"] == 4.2 and abs(g["head_radius_m"] - 0.02425) < 1e-9, g
for r, q in zip(rows, reactions):
    f = [float(r[k]) for k in ("glenoid_Fx_anterior_N", "glenoid_Fy_superior_N", "glenoid_Fz_lateral_N")]
    assert abs(math.sqrt(sum(x * x for x in f)) - float(q["GH_f"])) < 1e-6 * float(q["GH_f"]), (r, q["GH_f"])
    assert abs(f[2] + float(r["compression_N"])) < 1e-6 * float(q["GH_f"]), r
    assert abs(math.hypot(f[0], f[1]) - float(r["shear_N"])) < 1e-6 * float(q["GH_f"]), r
    angle = math.degrees(math.atan2(float(r["shear_N"]), float(r["compression_N"])))
    assert abs(float(r["glenoid_force_angle_deg"]) - angle) < 1e-6, r
assert len(rows) == s["frames"], len(rows)
util = max(float(r["utilisation"]) for r in rows)
margin = min(float(r["margin"]) for r in rows)
assert abs(util - s["max_gh_utilisation"]) < 1e-9 and abs(margin - s["min_gh_stability_margin"]) < 1e-9, (util, margin)
for r in rows:
    c, sh = float(r["compression_N"]), float(r["shear_N"])
    assert c > 0, r
    assert abs(math.hypot(float(r["ratio_e0"]), float(r["ratio_e90"])) - sh / c) < 1e-9, r
PY
check_report "$tmp/solve/report.html" none || fail "report.html written by solve (before emg compare)"
mv "$tmp/solve/report.html" "$tmp/solve/report_prev.html"
"$girdle" report "$tmp/solve" >"$tmp/report.txt" || fail "girdle report exited non-zero"
grep -q "written to .*report.html" "$tmp/report.txt" || fail "girdle report output: $(cat "$tmp/report.txt")"
check_report "$tmp/solve/report.html" emg || fail "report.html written by girdle report"
ls -a "$tmp/solve" | grep -q "partial" && fail "girdle report left a temporary file: $(ls -a "$tmp/solve")"
rm "$tmp/solve/emg_compare.json"
"$girdle" report "$tmp/solve" --quiet || fail "girdle report without emg_compare.json"
check_report "$tmp/solve/report.html" none || fail "report.html without EMG"
"$girdle" solve --quiet --no-report --out "$tmp/norep" || fail "solve --no-report exited non-zero"
[ -e "$tmp/norep/report.html" ] && fail "solve --no-report wrote report.html"
# Bad input: one clear line and a non-zero exit.
"$girdle" report "$tmp/does-not-exist" 2>"$tmp/err.txt" && fail "report of a missing folder should fail"
[ "$(wc -l <"$tmp/err.txt")" -eq 1 ] && grep -q "no such folder" "$tmp/err.txt" || fail "report of a missing folder: $(cat "$tmp/err.txt")"
rm "$tmp/norep/forces.csv"
"$girdle" report "$tmp/norep" 2>"$tmp/err.txt" && fail "report without forces.csv should fail"
[ "$(wc -l <"$tmp/err.txt")" -eq 1 ] && grep -q "no forces.csv" "$tmp/err.txt" || fail "report without forces.csv: $(cat "$tmp/err.txt")"
[ -e "$tmp/norep/report.html" ] && fail "a failed report left report.html behind"

# compare loads: a "measurement" made of the solve's own GH force 0.4 s later (CSV without F, upper
# case) is found by --time-offset auto with no error left; the S8R rows with the offset of their
# README; an unknown joint, a malformed file and a bad offset are one line each.
python3 - "$tmp/solve/reactions_N.csv" "$tmp/meas.csv" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
with open(sys.argv[2], "w") as f:
    f.write("Time,FX,FY,FZ\n")
    for r in rows:
        f.write("%.6f,%s,%s,%s\n" % (float(r["time"]) + 0.4, r["GH_fx"], r["GH_fy"], r["GH_fz"]))
PY
if "$girdle" compare loads "$tmp/solve" "$tmp/meas.csv" --time-offset auto --out "$tmp/cmp" --json >"$tmp/cmp_loads.json"; then
  python3 - "$tmp/cmp_loads.json" "$tmp/cmp" <<'PY' || fail "compare loads --time-offset auto values"
import csv, json, sys
j = json.load(open(sys.argv[1]))
assert j == json.load(open(sys.argv[2] + "/load_comparison.json"))
a, fr, r = j["alignment"], j["frames"], j["resultant"]
assert a["method"] == "auto" and abs(a["offset_s"] - 0.4) < 0.05 + 1e-9 and a["search"]["fine_step_s"] > 0, a
assert j["inputs"]["measured_format"] == "csv" and j["inputs"]["measured_resultant"] == "computed from Fx, Fy, Fz", j["inputs"]
assert fr["predicted"] == 141 and fr["compared"] + fr["excluded_outside_measured"] == 141 and fr["compared"] >= 132, fr
assert r["rmse_N"] < 1e-3 and r["correlation"] > 0.99999 and abs(r["bias_N"]) < 1e-3, r
assert j["components"]["frame"].startswith("gh_stability.csv") and j["by_elevation"]["bands"], j["components"]
rows = list(csv.DictReader(open(sys.argv[2] + "/load_comparison.csv")))
assert len(rows) == 141 and sum(r["status"] == "compared" for r in rows) == fr["compared"]
PY
  [ "$(grep -c "<svg" "$tmp/cmp/load_comparison.html")" -eq 2 ] || fail "load_comparison.html should have 2 plots"
else
  fail "compare loads --time-offset auto exited non-zero"
fi
s8r="$src/tests/data/orthoload-s8r/S8R_200809_1_39_MSffkg1_tx_first40.txt"
"$girdle" compare loads "$tmp/solve" "$s8r" --time-offset 0.812 >"$tmp/cmp_s8r.txt" || fail "compare loads S8R exited non-zero"
grep -q "time offset      0.8120 s (t_measured = t_predicted + offset; given by --time-offset)" "$tmp/cmp_s8r.txt" ||
  fail "compare loads S8R summary: $(cat "$tmp/cmp_s8r.txt")"
python3 - "$tmp/solve/compare_GH/load_comparison.json" <<'PY' || fail "compare loads S8R values"
import json, sys
j = json.load(open(sys.argv[1]))
# 40 samples, 0.812-1.213 s: the predicted frames t = 0 ... 0.40 s fall inside.
assert j["inputs"]["measured_format"] == "orthoload" and j["inputs"]["measured_samples"] == 40, j["inputs"]
assert j["alignment"] == {"convention": "t_measured = t_predicted + offset_s", "method": "given", "offset_s": 0.812}, j["alignment"]
assert j["frames"]["compared"] == 9 and j["frames"]["excluded_outside_measured"] == 132, j["frames"]
assert j["resultant"]["measured_peak"]["F_N"] == 177.08 and j["components"]["Fz"]["n"] == 9, j["resultant"]
PY
"$girdle" compare loads "$tmp/solve" "$s8r" --joint ELBOW --out "$tmp/cmp" 2>"$tmp/err.txt" && fail "compare loads --joint ELBOW should fail"
[ "$(wc -l <"$tmp/err.txt")" -eq 1 ] && grep -q "unknown joint 'ELBOW': .*reactions_N.csv has .*SC, AC, GH, HU" "$tmp/err.txt" ||
  fail "compare loads --joint ELBOW: $(cat "$tmp/err.txt")"
printf 'time,Fx,Fy,Fz\n0,1,2,3\n0.1,1,two,3\n' >"$tmp/bad_meas.csv"
"$girdle" compare loads "$tmp/solve" "$tmp/bad_meas.csv" --out "$tmp/cmp" 2>"$tmp/err.txt" && fail "compare loads of a malformed file should fail"
[ "$(wc -l <"$tmp/err.txt")" -eq 1 ] && grep -q "bad_meas.csv line 3, column 'Fy': 'two' is not a number" "$tmp/err.txt" ||
  fail "compare loads malformed file: $(cat "$tmp/err.txt")"
"$girdle" compare loads "$tmp/solve" "$s8r" --time-offset soon 2>"$tmp/err.txt" && fail "compare loads --time-offset soon should fail"
grep -q "must be a number of seconds or 'auto', got 'soon'" "$tmp/err.txt" || fail "compare loads --time-offset soon: $(cat "$tmp/err.txt")"

# --disable: the segment carries no force, the summary says so; an unknown segment is named.
"$girdle" solve --disable SUPR --quiet --out "$tmp/nosupr" || fail "solve --disable SUPR exited non-zero"
python3 - "$tmp/nosupr" <<'PY' || fail "solve --disable SUPR values"
import csv, json, sys
j = json.load(open(sys.argv[1] + "/summary.json"))
assert j["disabled_segments"] == ["SUPR"] and j["peak_muscle_force_N"]["SUPR"] == 0.0, j["disabled_segments"]
rows = list(csv.DictReader(open(sys.argv[1] + "/forces.csv")))
assert len(rows) == 141 and all(float(r["SUPR"]) == 0.0 for r in rows)
PY
"$girdle" solve --glenoid-inclination-deg 95 --out "$tmp/nope" 2>"$tmp/err.txt" && fail "solve --glenoid-inclination-deg 95 should fail"
grep -q "glenoid-inclination-deg" "$tmp/err.txt" || fail "the glenoid inclination error should name the option: $(cat "$tmp/err.txt")"
"$girdle" solve --disable SUPR,NOPE --out "$tmp/nope" 2>"$tmp/err.txt" && fail "solve --disable NOPE should fail"
grep -q "no muscle segment named 'NOPE'" "$tmp/err.txt" || fail "solve --disable NOPE message: $(cat "$tmp/err.txt")"
# --progress jsonl: one JSON object per frame on stderr (between a start and an end record), the
# last with every frame done.
"$girdle" solve --mode per-frame --no-stability --quiet --progress jsonl --out "$tmp/prog" 2>"$tmp/prog.jsonl" || fail "solve --progress jsonl"
python3 - "$tmp/prog.jsonl" <<'PY' || fail "solve --progress jsonl lines"
import json, sys
lines = [r for r in (json.loads(l) for l in open(sys.argv[1]) if l.strip()) if r["event"] == "progress"]
assert len(lines) == 141 and lines[-1]["frames_done"] == 141 and lines[-1]["mode"] == "per-frame", lines[-1:]
PY
# An output folder that cannot be written is refused before the solve, in one line.
"$girdle" solve --out /proc/girdle-cannot-write --quiet 2>"$tmp/err.txt" && fail "solve: an unwritable folder should fail"
grep -q "cannot write to the output folder /proc/girdle-cannot-write" "$tmp/err.txt" || fail "solve: unwritable folder message: $(cat "$tmp/err.txt")"
ls "$tmp/solve" | grep -q partial && fail "solve left *.partial files behind"
# Without reserves and without the deltoid and supraspinatus the arm cannot be raised past
# ~20 deg: exit code 3, the failed frames named with the equation they miss, the feasible
# frames' results kept.
"$girdle" motion abduction --start-deg 13 --end-deg 40 --duration 2 --rate 5 --out "$tmp/short.sto" >/dev/null ||
  fail "motion abduction (short)"
"$girdle" solve --motion "$tmp/short.sto" --no-reserves --no-stability --mode per-frame --disable DLTa,DLTc,DLTs,SUPR \
  --out "$tmp/nores" >"$tmp/nores.txt" 2>&1
rc=$?
[ "$rc" -eq 3 ] || fail "solve --no-reserves: exit code $rc, expected 3"
# Which equation Ipopt's infeasible point misses most is not unique (Humerus_mx before the
# bone-pin model, Scapula_my or Ulna_my now): the line must name one body equation.
grep -Eq "FAILED .*infeasible, (Humerus|Scapula|Ulna|Radius|Clavicle)_m[xyz] off by" "$tmp/nores.txt" ||
  fail "solve --no-reserves should name the equation a failed frame misses: $(head -8 "$tmp/nores.txt")"
grep -q "FAILED      7 of 11 frames" "$tmp/nores.txt" || fail "solve --no-reserves: 7 of 11 frames should fail: $(head -8 "$tmp/nores.txt")"
[ -s "$tmp/nores/activations.csv" ] || fail "solve --no-reserves should still write the results"
# With the muscles the default abduction needs no reserve at all (the conoid ligament holds the
# clavicle's spin; models/quental2012/README.md section 9).
"$girdle" solve --no-reserves --no-report --quiet --out "$tmp/nores_ok" || fail "solve --no-reserves on the default abduction should succeed"
# The two linear solvers: the default one (girdle's band KKT solver) and MUMPS give the same
# activations; summary.json names each.
"$girdle" solve --linear-solver mumps --no-report --quiet --out "$tmp/mumps" || fail "solve --linear-solver mumps"
python3 - "$tmp/norep" "$tmp/mumps" <<'PY' || fail "solve --linear-solver mumps: results differ from the default"
import csv, json, sys
default, mumps = (json.load(open(d + "/summary.json")) for d in sys.argv[1:])
assert default["linear_solver"] == ["schur"] and mumps["linear_solver"] == ["mumps"], (default["linear_solver"], mumps["linear_solver"])
rows = [list(csv.reader(open(d + "/activations.csv"))) for d in sys.argv[1:]]
assert rows[0][0] == rows[1][0] and len(rows[0]) == len(rows[1]) == 142
worst = max(abs(float(a) - float(b)) for ra, rb in zip(rows[0][1:], rows[1][1:]) for a, b in zip(ra, rb))
assert worst < 1e-8, worst
PY
# A motion with a NaN: exit code non-zero and a message naming the frame.
"$girdle" motion abduction --out "$tmp/abd.sto" >/dev/null || fail "motion abduction for the NaN test"
awk 'BEGIN{done=0} /^[0-9]/ && !done && ++n == 5 {$3 = "nan"; done=1} {print}' OFS='\t' "$tmp/abd.sto" >"$tmp/nan.sto"
"$girdle" solve --motion "$tmp/nan.sto" --out "$tmp/nan" 2>"$tmp/err.txt" && fail "solve: a NaN motion should fail"
grep -q "line [0-9]* (data row 5)" "$tmp/err.txt" || fail "solve: the NaN error should name the line and row: $(cat "$tmp/err.txt")"

# Bad arguments, every command: a non-zero exit, one line that names the culprit, at once (no
# solve or motion is computed first), and no result file left behind. A regular file stands
# in for an unwritable folder (root may write anywhere else).
touch "$tmp/a_file"
bad_args() {  # EXPECTED_TEXT CMD...
  local want=$1 start out rc
  shift
  start=$(date +%s.%N)
  out=$("$girdle" "$@" 2>&1 >/dev/null)
  rc=$?
  [ "$rc" -ne 0 ] || { fail "girdle $*: exit code 0"; return; }
  grep -q -- "$want" <<<"$out" || fail "girdle $*: message '$out' lacks '$want'"
  [ "$(head -1 <<<"$out" | wc -c)" -le 300 ] || fail "girdle $*: the first line is too long: $out"
  python3 -c "import sys; sys.exit(float(sys.argv[2]) - float(sys.argv[1]) > 3)" "$start" "$(date +%s.%N)" ||
    fail "girdle $*: took more than 3 s to refuse"
}
bad_args "cannot open the file (nope.yaml)" solve --model nope.yaml --out "$tmp/bad1"
bad_args "nope.sto: cannot open the file" solve --motion nope.sto --out "$tmp/bad1"
bad_args "fast not in" solve --mode fast --out "$tmp/bad1"
bad_args "--objective: fast not in" solve --objective fast --out "$tmp/bad1"
bad_args "must be a positive number, got '-1'" solve --reserve-weight -1 --out "$tmp/bad1"
bad_args "must be a positive number, got 'abc'" solve --body-mass-kg abc --out "$tmp/bad1"
bad_args "loud not in" solve --progress loud --out "$tmp/bad1"
bad_args "--linear-solver: ma57 not in" solve --linear-solver ma57 --out "$tmp/bad1"
bad_args "no muscle segment named 'NOPE'" solve --disable NOPE --out "$tmp/bad1"
bad_args "cannot write to the output folder $tmp/a_file/sub" solve --out "$tmp/a_file/sub"
bad_args "unknown option '--bogus'" solve --bogus
bad_args "no folder $tmp/a_file (it is a file)" motion abduction --out "$tmp/a_file/m.sto"
bad_args "no folder $tmp/missing" motion abduction --out "$tmp/missing/m.sto"
bad_args "it is a folder" motion shrug --out "$tmp"
bad_args "must stay within 1° to 179°" motion abduction --start-deg 500 --out "$tmp/bad.sto"
bad_args "nope.mot: cannot open the file" motion angles nope.mot --out "$tmp/bad.sto"
bad_args "nope.sto: cannot open the file" motion check nope.sto
bad_args "xml not in" paths --motion abduction --out "$tmp/bad_paths.sto" --format xml
bad_args "no folder $tmp/a_file" paths --motion abduction --out "$tmp/a_file/p.sto"
bad_args "no folder $tmp/a_file" model reference-lengths quental2012 --out "$tmp/a_file/r.csv"
bad_args "cannot open the file (nope.yaml)" model check nope.yaml
bad_args "no such folder" report "$tmp/missing"
bad_args "no summary.json" report "$tmp"
bad_args "nope.csv: cannot open the file" emg onoff nope.csv --out "$tmp/bad_emg"
bad_args "cannot write to the output folder $tmp/a_file/e" emg onoff "$tmp/emg.csv" --out "$tmp/a_file/e"
bad_args "activations.csv: cannot open the file" emg compare "$tmp/missing" "$tmp/emg.csv" --map "$tmp/map.txt"
bad_args "A subcommand is required" motion
for f in bad1/activations.csv bad.sto bad_paths.sto bad_paths.csv bad_emg/onoff.json; do
  [ -e "$tmp/$f" ] && fail "a refused command left $f behind"
done
ls -a "$tmp" "$tmp"/* 2>/dev/null | grep -q "\.partial$" && fail "a *.partial file was left behind"
# OpenSim's arm26 from the command line: an .osim model with an IK .mot (degrees, marker
# columns ignored) solves OpenSim's static optimisation (no coupling, reserves, passive force).
arm="$src/tests/data/opensim-arm26"
if "$girdle" solve --model "$arm/arm26.osim" --motion "$arm/arm26_InverseKinematics.mot" --objective activation2 \
    --mode per-frame --quiet --no-report --out "$tmp/arm26"; then
  python3 - "$tmp/arm26" <<'PY' || fail "solve arm26.osim results"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/activations.csv")))
assert len(rows) == 121, len(rows)  # unfiltered: the file's own 121 rows
assert list(rows[0].keys()) == ["time", "TRIlong", "TRIlat", "TRImed", "BIClong", "BICshort", "BRA"], rows[0].keys()
assert all(1e-5 - 1e-9 <= float(r[m]) <= 1 for r in rows for m in list(r)[1:])
PY
else
  fail "solve arm26.osim exited non-zero"
fi
# --opensim-setup: the AnalyzeTool setup gives model, coordinates, 0.25-0.75 s, 6 Hz and
# activation_exponent 2; the result is OpenSim's within its test's tolerance.
if "$girdle" solve --opensim-setup "$arm/arm26_Setup_StaticOptimization.xml" --quiet --no-report --out "$tmp/arm26so"; then
  python3 - "$tmp/arm26so" "$arm" <<'PY' || fail "solve --opensim-setup results"
import csv, math, sys
ours = list(csv.DictReader(open(sys.argv[1] + "/activations.csv")))
assert len(ours) == 61 and abs(float(ours[0]["time"]) - 0.2499997) < 1e-6, (len(ours), ours[0]["time"])
lines = open(sys.argv[2] + "/std_Thelen2003Muscle_arm26_StaticOptimization_activation.sto").read().split("endheader")[1].split("\n")
std = [l.split() for l in lines if l.strip()]
labels, std = std[0], [[float(x) for x in r] for r in std[1:]]
def at(t):  # the standard row at our time
    row = min(std, key=lambda r: abs(r[0] - t))
    assert abs(row[0] - t) < 1e-6, (row[0], t)
    return row
for j, m in enumerate(labels[1:], 1):
    d = [float(r[m]) - at(float(r["time"]))[j] for r in ours]
    rms = math.sqrt(sum(x * x for x in d) / (len(d) - 1))
    assert rms < 0.025, (m, rms)
PY
else
  fail "solve --opensim-setup exited non-zero"
fi
# arm26 with its muscles as Millard2012EquilibriumMuscle, made as OpenSim's test makes it (the
# class renamed, Millard's defaults for the rest): the solve uses OpenSim's Millard Bezier curves
# and is within OpenSim's own tolerance for this class (0.04 activation, 5 N RMS) of its
# reference (the De Groote stand-in used before misses it: 5.8 N), and is not the Thelen result
# (BIClong differs from Thelen's reference by > 0.02; girdle's Thelen solve is within 0.002).
sed 's/Thelen2003Muscle/Millard2012EquilibriumMuscle/g' "$arm/arm26.osim" >"$tmp/arm26_millard.osim"
if "$girdle" solve --model "$tmp/arm26_millard.osim" --motion "$arm/arm26_InverseKinematics.mot" --objective activation2 \
    --lowpass-hz 6 --time-range 0.25 0.75 --mode per-frame --quiet --no-report --out "$tmp/arm26millard"; then
  python3 - "$tmp/arm26millard" "$arm" <<'PY' || fail "solve arm26 as Millard muscles: results"
import csv, math, sys
def std(name, kind):
    lines = open(sys.argv[2] + "/std_" + name + "_arm26_StaticOptimization_" + kind + ".sto").read().split("endheader")[1].split("\n")
    rows = [l.split() for l in lines if l.strip()]
    return rows[0], [[float(x) for x in r] for r in rows[1:]]
def rms(ours, table, muscle):
    labels, rows = table
    j = labels.index(muscle)
    d = []
    for r in ours:
        row = min(rows, key=lambda s: abs(s[0] - float(r["time"])))
        assert abs(row[0] - float(r["time"])) < 1e-6, (row[0], r["time"])
        d.append(float(r[muscle]) - row[j])
    return math.sqrt(sum(x * x for x in d) / (len(d) - 1))
for kind, tol in (("activation", 0.04), ("force", 5.0)):
    ours = list(csv.DictReader(open(sys.argv[1] + ("/activations.csv" if kind == "activation" else "/forces.csv"))))
    assert len(ours) == 61, len(ours)
    millard = std("Millard2012EquilibriumMuscle", kind)
    for m in millard[0][1:]:
        assert rms(ours, millard, m) < tol, (kind, m, rms(ours, millard, m))
    if kind == "activation":
        assert rms(ours, std("Thelen2003Muscle", kind), "BIClong") > 0.02, "the Thelen curves were used"
PY
else
  fail "solve arm26 as Millard muscles exited non-zero"
fi
# The InverseDynamicsTool setup gives its time range (0 to 1 s: 121 frames of OpenSim's grid);
# the model and motion given here win over the setup's (ID/ holds no copy of the .mot).
"$girdle" solve --model "$arm/arm26.osim" --motion "$arm/arm26_InverseKinematics.mot" \
    --opensim-setup "$arm/ID/arm26_Setup_InverseDynamics.xml" --objective activation2 \
    --mode per-frame --quiet --no-report --out "$tmp/arm26id" || fail "solve with the ID setup"
python3 - "$tmp/arm26id" <<'PY' || fail "solve with the ID setup: frames"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/activations.csv")))
assert len(rows) == 121 and abs(float(rows[0]["time"]) + 2e-7) < 1e-6, (len(rows), rows[0]["time"])
PY
# A CoordinateActuator in OpenSim's static optimisation: the closed-form answer of
# tests/data/coordinate-actuator/README.md (min a² + u² with 24 a + 2 u = 4.905), the
# actuator under its OpenSim name in reserves (force, N·m) and reserve_controls (control).
ca="$src/tests/data/coordinate-actuator"
for mode in per-frame global; do
  if "$girdle" solve --model "$ca/pin_muscle_actuator.osim" --motion "$ca/static.mot" --objective activation2 \
      --mode "$mode" --quiet --no-report --out "$tmp/actuator-$mode"; then
    python3 - "$tmp/actuator-$mode" <<'PY' || fail "solve with a CoordinateActuator ($mode): values"
import csv, sys
d = sys.argv[1]
act = list(csv.DictReader(open(d + "/activations.csv")))
ctl = list(csv.DictReader(open(d + "/reserve_controls.csv")))
frc = list(csv.DictReader(open(d + "/reserves.csv")))
fr = list(csv.DictReader(open(d + "/frames.csv")))
assert list(ctl[0].keys()) == ["time", "q_actuator"], ctl[0].keys()
w = 2 * 9.81 * 0.25
for a, c, f, s in zip(act, ctl, frc, fr):
    assert abs(float(a["lifter"]) - 24 * w / 580) < 1e-6, a
    assert abs(float(c["q_actuator"]) - 2 * w / 580) < 1e-6, c
    assert abs(float(f["q_actuator"]) - 4 * w / 580) < 2e-6, f
    assert float(s["ok"]) == 1 and float(s["max_equation_residual"]) < 1e-8, s
assert len(act) == 5
PY
  else
    fail "solve with a CoordinateActuator ($mode) exited non-zero"
  fi
done
# The thoracoscapular subject model: its ForceSet (33 muscles with five MovingPathPoints, 17
# CoordinateActuators) imports; paths writes lengths and moment arms along the first second of
# ABD01; solve runs, every frame optimal, the actuators reported under their names.
tsm="$src/tests/data/thoracoscapular-forces"
tsm_model="$src/tests/data/thoracoscapular/TSM_subject_noWeight.osim"
if "$girdle" paths --model "$tsm_model" --motion "$tsm/ABD01.mot" --moment-arms \
    --out "$tmp/tsm_paths" >"$tmp/tsm_paths.txt" 2>&1; then
  python3 - "$tmp" <<'PY' || fail "paths on the thoracoscapular model: values"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/tsm_paths.csv")))
assert len(rows) == 1091, len(rows)
L = [float(r["LatissimusDorsi_S_length_m"]) for r in rows]
assert 0.2 < min(L) and max(L) < 0.35, (min(L), max(L))
arms = list(csv.DictReader(open(sys.argv[1] + "/tsm_paths_moment_arm_shoulder_elv.csv")))
assert len(arms) == 1091 and "LatissimusDorsi_S" in arms[0], list(arms[0].keys())[:4]
r = [float(a["LatissimusDorsi_S"]) for a in arms]
assert all(abs(x) < 0.1 for x in r), (min(r), max(r))
PY
else
  fail "paths on the thoracoscapular model exited non-zero: $(tail -3 "$tmp/tsm_paths.txt")"
fi
if "$girdle" solve --model "$tsm_model" --motion "$tsm/ABD01.mot" --objective activation2 \
    --time-range 0 0.5 --mode per-frame --quiet --no-report --out "$tmp/tsm_solve"; then
  python3 - "$tmp/tsm_solve" <<'PY' || fail "solve on the thoracoscapular model: values"
import csv, json, sys
d = sys.argv[1]
fr = list(csv.DictReader(open(d + "/frames.csv")))
assert len(fr) == 51 and all(float(r["ok"]) == 1 and float(r["max_equation_residual"]) < 1e-6 for r in fr)
res = list(csv.DictReader(open(d + "/reserves.csv")))
names = list(res[0].keys())[1:]
assert len(names) == 17 and names[4] == "ground_thorax_ty_actuator" and names[-1] == "axial_rot_actuator", names
# The thorax actuators carry the model: ty near its weight (24.68 kg) plus the IK's inertia.
ty = [float(r["ground_thorax_ty_actuator"]) for r in res]
assert 150 < sum(ty) / len(ty) < 350, sum(ty) / len(ty)
assert len(list(csv.DictReader(open(d + "/activations.csv")))[0]) == 34
PY
else
  fail "solve on the thoracoscapular model exited non-zero"
fi
# What girdle would not honour is refused, naming the element.
cp "$arm/arm26_Setup_StaticOptimization.xml" "$tmp/setup.xml"
sed -i 's|<external_loads_file>  </external_loads_file>|<external_loads_file>loads.xml</external_loads_file>|' "$tmp/setup.xml"
"$girdle" solve --opensim-setup "$tmp/setup.xml" --model "$arm/arm26.osim" --motion "$arm/arm26_InverseKinematics.mot" \
  --quiet --out "$tmp/bad" 2>"$tmp/err.txt" && fail "solve: a setup with external loads should fail"
grep -q "<external_loads_file> is set" "$tmp/err.txt" || fail "solve: external loads message: $(cat "$tmp/err.txt")"
# An unsupported wrap type: one message naming its type, name and what to do.
sed 's/WrapCylinder name="TRI"/WrapTorus name="TRI"/' "$arm/arm26.osim" |
  awk '/<WrapTorus name="TRI">/{t=1} t && /<\/WrapCylinder>/{sub("</WrapCylinder>","</WrapTorus>"); t=0} {print}' >"$tmp/torus.osim"
"$girdle" solve --model "$tmp/torus.osim" --motion "$arm/arm26_InverseKinematics.mot" --quiet --out "$tmp/torus" 2>"$tmp/err.txt" &&
  fail "solve: a WrapTorus should be refused"
grep -q "WrapTorus TRI.*not supported.*WrapCylinder, WrapSphere and WrapEllipsoid" "$tmp/err.txt" ||
  fail "solve: WrapTorus message: $(cat "$tmp/err.txt")"
[ "$(grep -c . "$tmp/err.txt")" -eq 1 ] || fail "solve: WrapTorus: one message expected: $(cat "$tmp/err.txt")"
# Variants (docs/variants.md): a variant file plus --set, the files a reverse prosthesis writes,
# and one clear line naming the key for an unknown key, a bad value and a bad combination.
cat >"$tmp/variant.yaml" <<'YAML'
# reverse prosthesis, 5 mm more medial than the preset
rsa:
  preset: grammont
  medialise_mm: 25
YAML
if "$girdle" solve --variant "$tmp/variant.yaml" --set weaken.SUPR=0.5 --out "$tmp/rsa" --json --no-report >"$tmp/rsa.json"; then
  python3 - "$tmp/rsa.json" "$tmp/rsa" <<'PY' || fail "solve --variant values"
import csv, json, sys
j = json.load(open(sys.argv[1]))
v = j["variant"]
assert v["description"] == "rsa=grammont rsa.medialise_mm=25 weaken.SUPR=0.5", v["description"]
assert v["rsa"]["medialise_mm"] == 25 and abs(v["rsa"]["cone_ratio_limit"] - 1.118) < 1e-3, v["rsa"]
rows = {r["segment"]: r for r in csv.DictReader(open(sys.argv[2] + "/variant_paths.csv"))}
assert len(rows) == 37 and float(rows["DLTa"]["mean_arm_variant_mm"]) > float(rows["DLTa"]["mean_arm_base_mm"]), rows["DLTa"]
imp = list(csv.DictReader(open(sys.argv[2] + "/impingement.csv")))
assert len(imp) == 141 and all(float(r["min_mm"]) >= 0 for r in imp)
assert v["impingement"]["impinged_frames"] == sum(int(r["impinged"]) for r in imp)
PY
  # The report names the variant and draws the reverse cone, not the glenoid polygon.
  "$girdle" report "$tmp/rsa" >/dev/null || fail "report of a variant solve"
  grep -q "Model variant <code>rsa=grammont rsa.medialise_mm=25 weaken.SUPR=0.5</code>" "$tmp/rsa/report.html" ||
    fail "report.html does not name the variant"
  grep -q "<title>reverse cone about the cup axis</title>" "$tmp/rsa/report.html" || fail "report.html: no reverse cone"
else
  fail "solve --variant exited non-zero"
fi
for bad in "hieght_m=1.8|variant key 'hieght_m': unknown key" "height_m=180|variant key 'height_m': must be in \[1.2, 2.3\] m, got 180" \
           "rsa.cup_depth_mm=x|variant key 'rsa.cup_depth_mm': expected a number" "weaken.NOPE=0.5|variant key 'weaken.NOPE': model quental2012 has no muscle segment"; do
  "$girdle" solve --set "${bad%%|*}" --out "$tmp/bad" --quiet 2>"$tmp/err.txt" && fail "solve --set ${bad%%|*} should fail"
  [ "$(wc -l <"$tmp/err.txt")" -eq 1 ] && grep -q "${bad#*|}" "$tmp/err.txt" || fail "solve --set ${bad%%|*}: $(cat "$tmp/err.txt")"
done
"$girdle" solve --set rsa=grammont --set head_radius_mm=25 --out "$tmp/bad" --quiet 2>"$tmp/err.txt" && fail "rsa with head_radius_mm should fail"
grep -q "variant key 'head_radius_mm, rsa'" "$tmp/err.txt" || fail "rsa with head_radius_mm: $(cat "$tmp/err.txt")"

# A measured-style motion: --time-range picks frames of any motion; an unassembled frame is
# left out and named (with its frame and time), the rest is solved and kept.
"$girdle" motion abduction --duration 1 --rate 10 --out "$tmp/tr.sto" >/dev/null || fail "motion abduction for --time-range"
python3 - "$tmp/tr.sto" "$tmp/tr_bad.sto" <<'PY' || fail "making a motion with an unassembled frame"
import sys
lines = open(sys.argv[1]).read().splitlines()
start = lines.index("endheader") + 1
header = lines[start].split("\t")
col = header.index("status")
row = lines[start + 4].split("\t")
row[col] = "3"  # frame 3 marked unassembled
lines[start + 4] = "\t".join(row)
open(sys.argv[2], "w").write("\n".join(lines) + "\n")
PY
"$girdle" solve --motion "$tmp/tr.sto" --time-range 0.25 0.75 --out "$tmp/tr_out" --progress none --no-report >"$tmp/tr.txt" 2>&1 ||
  fail "solve --time-range on a motion file: $(tail -3 "$tmp/tr.txt")"
grep -q "^frames      5$" "$tmp/tr.txt" || fail "solve --time-range 0.25 0.75 should solve 5 frames: $(head -3 "$tmp/tr.txt")"
"$girdle" solve --motion "$tmp/tr_bad.sto" --set hand_load_kg=1 --out "$tmp/tr_bad_out" --progress none --no-report >"$tmp/tr_bad.txt" 2>&1 ||
  fail "solve with an unassembled frame should solve the others: $(tail -3 "$tmp/tr_bad.txt")"
grep -q "frame 3 (t = 0.3 s) left out" "$tmp/tr_bad.txt" || fail "the unassembled frame should be named: $(head -3 "$tmp/tr_bad.txt")"
grep -q "variant key" "$tmp/tr_bad.txt" && fail "an unassembled frame is not the variant's fault: $(head -3 "$tmp/tr_bad.txt")"
python3 - "$tmp/tr_bad_out/summary.json" <<'PY' || fail "summary.json frames_left_out"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["frames"] == 10, j["frames"]
assert [f["frame"] for f in j["frames_left_out"]] == [3], j["frames_left_out"]
PY

# A motion file without its time column is refused, naming the file (it used to be read with
# the row numbers as times: a 1 s motion became 10 s; issue 18).
python3 - "$tmp/tr.sto" "$tmp/notime.sto" <<'PY' || fail "making a motion without a time column"
import sys
lines = open(sys.argv[1]).read().splitlines()
start = lines.index("endheader") + 1
out = lines[:start] + ["\t".join(l.split("\t")[1:]) for l in lines[start:]]
open(sys.argv[2], "w").write("\n".join(out) + "\n")
PY
"$girdle" motion check "$tmp/notime.sto" >/dev/null 2>"$tmp/notime_err.txt" && fail "a motion without time should be refused"
grep -q "notime.sto: no time column" "$tmp/notime_err.txt" || fail "no-time motion error: $(cat "$tmp/notime_err.txt")"

# A folder given where a file is expected is named as a folder (it was read as an empty file).
mkdir -p "$tmp/a_folder"
for cmd in "motion check" "model check" "motion markers" "motion angles"; do
  "$girdle" $cmd "$tmp/a_folder" >/dev/null 2>"$tmp/folder_err.txt" && fail "$cmd on a folder should fail"
  grep -q "is a folder, not a file" "$tmp/folder_err.txt" || fail "$cmd on a folder: $(cat "$tmp/folder_err.txt")"
done

# The paper's two inequality sets one at a time: --no-gh-stability keeps the ST compression
# rows (a minimum compression is reported, no GH margin), --no-st-compression the GH rows.
"$girdle" solve --no-gh-stability --out "$tmp/ngh" --progress none --no-report --json >"$tmp/ngh.json" 2>/dev/null ||
  fail "solve --no-gh-stability"
"$girdle" solve --no-st-compression --out "$tmp/nst" --progress none --no-report --json >"$tmp/nst.json" 2>/dev/null ||
  fail "solve --no-st-compression"
python3 - "$tmp/ngh.json" "$tmp/nst.json" <<'PY' || fail "--no-gh-stability / --no-st-compression summaries"
import json, sys
ngh, nst = (json.load(open(p)) for p in sys.argv[1:3])
assert ngh["min_gh_stability_margin"] is None and ngh["min_st_compression_N"] is not None, ngh
assert nst["min_st_compression_N"] is None and nst["min_gh_stability_margin"] is not None, nst
assert nst["max_gh_utilisation"] > 0.99 and ngh["max_gh_utilisation"] == 0.0
PY

# A population subject with a 0.6 mm acromiohumeral interval, whose muscles cannot balance the
# last frames: the weighted solve stops at Ipopt's acceptable level (the reserve cost dwarfs the
# muscles'), and the lexicographic solve that follows it is optimal, says so, and keeps the
# reserves (within its 1e-6 N m band).
acc_subject=(--set body_mass_kg=79 --set height_m=1.5726 --set rhythm_scale=0.1428 --set head_radius_mm=24.99
  --set ahi_mm=0.6024)
"$girdle" solve "${acc_subject[@]}" --out "$tmp/lex" --progress none --no-report >"$tmp/lex.txt" 2>&1 ||
  fail "the lexicographic solve should exit 0: $(tail -3 "$tmp/lex.txt")"
grep -q "^status      optimal$" "$tmp/lex.txt" || fail "lexicographic solve not optimal: $(head -3 "$tmp/lex.txt")"
grep -q "^note        reserves in use: solved lexicographically" "$tmp/lex.txt" ||
  fail "lexicographic solve without its note: $(head -8 "$tmp/lex.txt")"
# With --weighted-reserves the weighted solve is kept. At Ipopt's acceptable level with every
# frame within tolerance it is a result: exit 0, status "acceptable", acceptable_frames
# counted, no failed frame; its reserves agree with the lexicographic ones.
"$girdle" solve "${acc_subject[@]}" --weighted-reserves --out "$tmp/acc" --progress none --no-report >"$tmp/acc.txt" 2>&1 ||
  fail "an acceptable solve should exit 0: $(tail -3 "$tmp/acc.txt")"
python3 - "$tmp/acc/summary.json" <<'PY' || fail "acceptable solve summary"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["status"] == "acceptable" and j["failed_frames"] == 0 and j["acceptable_frames"] == j["frames"], j["status"]
assert j["reserve_refinement"] == "not_needed", j["reserve_refinement"]
PY
python3 - "$tmp/acc/summary.json" "$tmp/lex/summary.json" <<'PY' || fail "lexicographic against weighted solve"
import json, sys
w, lex = (json.load(open(p)) for p in sys.argv[1:3])
assert lex["status"] == "optimal" and lex["reserve_refinement"] == "adopted", lex["status"]
assert w["reserves_max"] > 0.1 and abs(lex["reserves_max"] - w["reserves_max"]) <= 1e-3, (w["reserves_max"], lex["reserves_max"])
gh_w, gh_l = w["peak_reaction_N"]["GH"], lex["peak_reaction_N"]["GH"]
assert abs(gh_w - gh_l) <= 0.02 * gh_w, (gh_w, gh_l)
PY
grep -q "^acceptable  141 of 141 frames" "$tmp/acc.txt" || fail "acceptable frames line: $(head -8 "$tmp/acc.txt")"
# What "acceptable" means is said where it is printed; its frames are not failures; the
# reserves stand in the same line.
grep -q "^status      acceptable (every frame holds its equations and bounds to tolerance" "$tmp/acc.txt" ||
  fail "acceptable status line should say what it means: $(head -3 "$tmp/acc.txt")"
grep -q "^FAILED" "$tmp/acc.txt" && fail "acceptable frames printed as FAILED: $(head -8 "$tmp/acc.txt")"
grep -Eq "^acceptable  141 of 141 frames .*; reserves (none used|[0-9.]+ N m at most)" "$tmp/acc.txt" ||
  fail "acceptable line without its reserves: $(grep ^acceptable "$tmp/acc.txt")"

# --tables: only the tables asked for, and summary.json (what a study's worker writes); a
# misspelt table is refused with the nearest name, before the solve.
"$girdle" solve --motion shrug --tables forces,reactions_N --out "$tmp/tables" --progress none >/dev/null 2>&1 ||
  fail "solve --tables"
[ "$(cd "$tmp/tables" && ls | tr '\n' ' ')" = "forces.csv forces.sto reactions_N.csv reactions_N.sto summary.json " ] ||
  fail "solve --tables wrote: $(ls "$tmp/tables")"
"$girdle" solve --motion shrug --tables force --out "$tmp/tables2" >"$tmp/tables2.txt" 2>&1 && fail "--tables force accepted"
grep -q "no table 'force' (did you mean 'forces'?)" "$tmp/tables2.txt" || fail "--tables error: $(cat "$tmp/tables2.txt")"
[ -e "$tmp/tables2" ] && fail "a refused --tables left its folder behind"

# A population subject without scapular rotation (rhythm_scale 0.003) at 106 deg of elevation:
# no muscle forces keep the GH force in the glenoid. Exit 3, and the reason is named per cause,
# in the console and in summary.json (the frames solve without the GH stability rows).
"$girdle" solve --set height_m=1.868 --set rhythm_scale=0.0033 --set head_radius_mm=24.28 --set ahi_mm=2.817 \
  --body-mass-kg 79 --time-range 5.8 6.1 --out "$tmp/infeasible" --progress none --no-report >"$tmp/inf.txt" 2>&1
[ $? -eq 3 ] || fail "an infeasible solve should exit 3: $(tail -3 "$tmp/inf.txt")"
grep -Eq "^infeasible  [1-9][0-9]* frames, t = .* deg\): no muscle forces within their bounds keep the GH force" "$tmp/inf.txt" ||
  fail "infeasible frames without their cause: $(cat "$tmp/inf.txt")"
python3 - "$tmp/infeasible/summary.json" <<'PY' || fail "infeasibility in summary.json"
import json, sys
j = json.load(open(sys.argv[1]))
causes = {e["cause"]: e for e in j["infeasibility"]}
assert list(causes) == ["gh_stability"], j["infeasibility"]
assert causes["gh_stability"]["frames"] >= 1 and causes["gh_stability"]["first_time_s"] >= 5.8, causes
PY

# subject fit on the lab's landmark file (empty declared columns, US2/RS2): a model file that
# model check reads, and JSON with the scale factors and the ellipsoid.
"$girdle" subject fit "$src/tests/data/orthoload-s8r/transformed_MSffkg1.trc" --body-mass-kg 84.6 --marker-map US2=US,RS2=RS \
  --out "$tmp/s8r.yaml" --json >"$tmp/s8r.json" 2>"$tmp/s8r_err.txt" || fail "subject fit S8R: $(cat "$tmp/s8r_err.txt")"
"$girdle" model check "$tmp/s8r.yaml" >/dev/null || fail "model check of the subject model"
python3 - "$tmp/s8r.json" <<'PY' || fail "subject fit --json values"
import json, sys
j = json.load(open(sys.argv[1]))
assert set(j["scale_factors"]) == {"thorax", "clavicle", "scapula", "humerus", "forearm"}, j["scale_factors"]
assert all(s["measured"] for s in j["scale_factors"].values())
assert j["ellipsoid"]["points"] > 1000 and j["ellipsoid"]["rms_distance_mm"] < 10, j["ellipsoid"]
assert j["marker_rms_mm"]["subject_model"] < 10 < j["marker_rms_mm"]["base_model"], j["marker_rms_mm"]
assert j["marker_weights"] == {"GH": 0.0}, j["marker_weights"]
PY
"$girdle" subject fit "$src/tests/data/orthoload-s8r/transformed_MSffkg1.trc" --body-mass-kg 84.6 --marker-map US3=US \
  --out "$tmp/x.yaml" 2>"$tmp/map_err.txt" && fail "a marker map naming an absent marker should fail"
grep -q "marker map US3=US: the file has no marker 'US3'" "$tmp/map_err.txt" || fail "marker map error: $(cat "$tmp/map_err.txt")"

# A new user's rough edges (issue 19): each answered in words, each with its own check.
# A misspelt command or option names what was given and the nearest spelling; CLI11's exit code stays.
did_you_mean() {  # EXPECTED_CODE EXPECTED_TEXT CMD...
  local code=$1 want=$2 out rc
  shift 2
  out=$("$girdle" "$@" 2>&1 >/dev/null)
  rc=$?
  [ "$rc" -eq "$code" ] || fail "girdle $*: exit code $rc, expected $code"
  grep -qF -- "$want" <<<"$out" || fail "girdle $*: message '$out' lacks \"$want\""
}
did_you_mean 106 "unknown command 'slove' (did you mean 'solve'?)" slove
did_you_mean 106 "girdle model: unknown command 'chek' (did you mean 'check'?)" model chek
did_you_mean 109 "girdle solve: unknown option '--outt' (did you mean '--out'?)" solve --outt "$tmp/x"
did_you_mean 109 "girdle motion abduction: unknown option '--end-dge' (did you mean '--end-deg'?)" motion abduction --end-dge 90
did_you_mean 106 "A subcommand is required: one of abduction, shrug" motion
# A name that is neither a file nor built-in lists the built-in names, the nearest first.
did_you_mean 1 "no motion file or built-in motion named 'abductoin' (did you mean 'abduction'?); built-in motions: abduction, shrug" \
  solve --motion abductoin --out "$tmp/typo"
did_you_mean 2 "model 'quental2013': neither a model file nor a built-in model (did you mean 'quental2012'?); built-in models:" \
  solve --model quental2013 --out "$tmp/typo"
did_you_mean 2 "(did you mean 'quental2012'?)" motion abduction --model quental2013
did_you_mean 1 "(did you mean 'sweep'?); built-in motions: abduction, shrug, sweep, elbow" paths --motion sweeep --out "$tmp/typo.sto"
[ -e "$tmp/typo" ] && fail "a refused solve left its --out folder behind"
# The sweep has no accelerations: a solve does not offer it.
did_you_mean 1 "'sweep' is a motion of \`girdle paths\` only (it has no accelerations); solve's built-in motions: abduction, shrug" \
  solve --motion sweep --out "$tmp/typo"

# solve without --out: results/MOTION-MODEL in the working folder, the run recorded in summary.json;
# the same run may overwrite it, another run may not without --force. The built-in shrug solves.
mkdir -p "$tmp/cwd"
(cd "$tmp/cwd" && "$girdle" solve --no-report --quiet && "$girdle" solve --no-report --quiet) ||
  fail "solve without --out (twice, the same run)"
python3 -c "import json,sys; r=json.load(open(sys.argv[1]))['run']; assert r == {'model': 'quental2012', 'motion': 'abduction', 'variant': ''}, r" \
  "$tmp/cwd/results/abduction-quental2012/summary.json" || fail "the default --out folder and its run record"
(cd "$tmp/cwd" && "$girdle" solve --motion shrug --no-report --quiet --progress none) || fail "solve --motion shrug"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['frames'] == 81 and j['run']['motion'] == 'shrug', j['frames']" \
  "$tmp/cwd/results/shrug-quental2012/summary.json" || fail "solve --motion shrug: 81 frames in results/shrug-quental2012"
(cd "$tmp/cwd" && "$girdle" solve --motion shrug --out results/abduction-quental2012 --quiet 2>"$tmp/err.txt") &&
  fail "solve into another run's folder should be refused"
grep -q "holds another solve (model quental2012, motion abduction); give another --out, or --force" "$tmp/err.txt" ||
  fail "refused overwrite message: $(cat "$tmp/err.txt")"
python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['run']['motion'] == 'abduction'" \
  "$tmp/cwd/results/abduction-quental2012/summary.json" || fail "a refused solve changed the other run's folder"
(cd "$tmp/cwd" && "$girdle" solve --motion shrug --out results/abduction-quental2012 --force --no-report --quiet --progress none) ||
  fail "solve --force into another run's folder"
python3 -c "import json,sys; assert json.load(open(sys.argv[1]))['run']['motion'] == 'shrug'" \
  "$tmp/cwd/results/abduction-quental2012/summary.json" || fail "solve --force did not overwrite"

# --disable SUPR,INFR: every frame within tolerance, exit 0, no FAILED line, reserves reported.
"$girdle" solve --disable SUPR,INFR --no-report --progress none --out "$tmp/supr_infr" >"$tmp/supr_infr.txt" 2>&1 ||
  fail "solve --disable SUPR,INFR should exit 0: $(head -8 "$tmp/supr_infr.txt")"
grep -q "^FAILED" "$tmp/supr_infr.txt" && fail "solve --disable SUPR,INFR prints FAILED: $(head -8 "$tmp/supr_infr.txt")"
grep -q "^reserves    " "$tmp/supr_infr.txt" || fail "solve --disable SUPR,INFR: no reserves line"

# A reverse prosthesis with the centre of rotation not lowered impinges on the scapula: the
# console and the report say on how many frames (summary.json's count).
"$girdle" solve --set rsa=grammont --set rsa.distalise_mm=0 --no-variant-paths --progress none --out "$tmp/rsa0" \
  >"$tmp/rsa0.txt" 2>&1 || fail "solve rsa.distalise_mm=0: $(tail -3 "$tmp/rsa0.txt")"
python3 - "$tmp/rsa0" "$tmp/rsa0.txt" <<'PY' || fail "impingement on the console and in report.html"
import json, re, sys
n = json.load(open(sys.argv[1] + "/summary.json"))["variant"]["impingement"]["impinged_frames"]
assert n > 0, n
console = open(sys.argv[2]).read()
assert re.search(rf"^impingement {n} of 141 frames at 0 mm clearance", console, re.M), console
html = open(sys.argv[1] + "/report.html", encoding="utf-8").read()
section = re.search(r'<section id="impingement">(.*?)</section>', html, re.S)
assert section and f"{n} of 141 frames at 0 mm clearance" in section.group(1), "no impingement section"
assert 'href="#impingement"' in html
assert "<h1>girdle solve report: model quental2012, motion abduction, variant rsa=grammont rsa.distalise_mm=0</h1>" in html
PY

# --progress jsonl in global mode: every stderr line JSON, the iteration counting up, a last
# record with the status and exit code.
"$girdle" solve --progress jsonl --no-report --out "$tmp/jsonl" >/dev/null 2>"$tmp/jsonl.err" || fail "solve --progress jsonl (global)"
python3 - "$tmp/jsonl.err" <<'PY' || fail "solve --progress jsonl (global) lines: $(head -2 "$tmp/jsonl.err")"
import json, sys
records = [json.loads(line) for line in open(sys.argv[1])]  # raises on any line that is not JSON
assert records[0]["event"] == "start" and records[0]["frames"] == 141, records[0]
iterations = [r["iteration"] for r in records if r["event"] == "progress"]
assert len(iterations) > 5 and iterations == sorted(iterations) and iterations[-1] > iterations[0], iterations
end = records[-1]
assert end["event"] == "end" and end["status"] == "optimal" and end["exit_code"] == 0 and end["frames"] == 141, end
PY

# The report names model and motion and lists the conoid ligament's peak; arm26's has no dead
# link, no empty shoulder section and no % body weight of a mass the model does not give.
"$girdle" report "$tmp/jsonl" --quiet || fail "girdle report (jsonl run)"
python3 - "$tmp/jsonl/report.html" <<'PY' || fail "report header and CONOID"
import re, sys
html = open(sys.argv[1], encoding="utf-8").read()
assert "<h1>girdle solve report: model quental2012, motion abduction</h1>" in html
peaks = re.search(r"Peak joint reactions \(% body weight\):</p><table.*?</table>", html, re.S).group(0)
assert "<th>CONOID</th>" in peaks and "<th>GH</th>" in peaks, peaks
PY
"$girdle" solve --model "$arm/arm26.osim" --motion "$arm/arm26_InverseKinematics.mot" --objective activation2 \
  --mode per-frame --progress none --out "$tmp/arm26rep" >"$tmp/arm26rep.txt" 2>&1 || fail "solve arm26 with its report"
grep -q "peak joint reactions (N; no body mass given)" "$tmp/arm26rep.txt" || fail "arm26 console: $(tail -4 "$tmp/arm26rep.txt")"
python3 - "$tmp/arm26rep" <<'PY' || fail "arm26 report"
import json, os, re, sys
html = open(sys.argv[1] + "/report.html", encoding="utf-8").read()
ids = set(re.findall(r'<section id="([a-z]+)">', html))
links = set(re.findall(r'href="#([a-z]+)"', html))
assert links and links <= ids, ("dead links", links - ids)
assert not ids & {"glenoid", "scapulothoracic", "reserves", "elevation"}, ids
assert "% body weight" not in html and "77.5" not in html
j = json.load(open(sys.argv[1] + "/summary.json"))
assert j["body_weight_N"] is None and "peak_reaction_BW" not in j and set(j["peak_reaction_N"]) == {"r_shoulder", "r_elbow"}, j
assert not os.path.exists(sys.argv[1] + "/reactions_BW.csv")
PY
# With a body mass given, % BW is back.
"$girdle" solve --model "$arm/arm26.osim" --motion "$arm/arm26_InverseKinematics.mot" --objective activation2 \
  --mode per-frame --body-mass-kg 70 --quiet --no-report --out "$tmp/arm26bw" || fail "solve arm26 --body-mass-kg"
[ -s "$tmp/arm26bw/reactions_BW.csv" ] || fail "arm26 --body-mass-kg 70: no reactions_BW.csv"

# EMG channel names with spaces (docs/emg.md's map uses them): onoff --out, --json and compare
# read the same file; envelopes.sto has the names with '_', envelopes.csv and onoff.json as given.
python3 - "$tmp/emg_spaces.csv" <<'PY'
import random, sys
random.seed(7)
with open(sys.argv[1], "w") as f:
    f.write("time,Deltoid acromial,Serratus anterior\n")
    for i in range(3001):
        t = i / 1000
        f.write(f"{t:.3f},{0.05 + random.gauss(0, 0.3 if 1 <= t <= 2.5 else 0.01):.6f},{0.05 + random.gauss(0, 0.01):.6f}\n")
PY
"$girdle" emg onoff "$tmp/emg_spaces.csv" --out "$tmp/emg_spaces" --json >"$tmp/emg_spaces.json" 2>"$tmp/err.txt" ||
  fail "emg onoff --out with spaced channel names: $(cat "$tmp/err.txt")"
python3 - "$tmp/emg_spaces" "$tmp/emg_spaces.json" <<'PY' || fail "emg onoff with spaced channel names: files"
import csv, json, sys
printed = json.load(open(sys.argv[2]))
detail = json.load(open(sys.argv[1] + "/onoff.json"))
assert set(printed) == set(detail) == {"Deltoid acromial", "Serratus anterior"}, printed
(on, off), = printed["Deltoid acromial"]
assert abs(on - 1.0) < 0.1 and abs(off - 2.5) < 0.1, (on, off)
assert detail["Deltoid acromial"]["envelopes_sto_column"] == "Deltoid_acromial"
assert next(csv.reader(open(sys.argv[1] + "/envelopes.csv"))) == ["time", "Deltoid acromial", "Serratus anterior"]
assert "Deltoid_acromial" in open(sys.argv[1] + "/envelopes.sto").read()
PY
printf 'Deltoid acromial: DLTa\nSerratus anterior: SRAs, SRAm, SRAi\n' >"$tmp/map_spaces.txt"
"$girdle" emg compare "$tmp/jsonl" "$tmp/emg_spaces.csv" --map "$tmp/map_spaces.txt" --json >"$tmp/cmp_spaces.json" ||
  fail "emg compare with spaced channel names"
python3 -c "import json,sys; j=json.load(open(sys.argv[1])); assert j['Deltoid acromial']['segments'] == ['DLTa'], j" \
  "$tmp/cmp_spaces.json" || fail "emg compare with spaced channel names: values"
"$girdle" emg onoff "$tmp/nope.csv" --out "$tmp/emg_new/sub" 2>/dev/null && fail "emg onoff of a missing file should fail"
[ -e "$tmp/emg_new" ] && fail "a failed emg onoff left its --out folder behind"

# --help of --objective and --set: one line per objective and per variant key.
"$girdle" solve --help >"$tmp/help.txt"
for word in "energy  " "activation2  " "stress2  " "minmax  " "weaken.SEG  " "rsa.neck_shaft_deg  " "hand_load_kg  "; do
  [ "$(grep -c -- "^ *$word" "$tmp/help.txt")" -eq 1 ] || fail "solve --help: no single line for '$word'"
done

[ "$failures" -eq 0 ] && echo "cli tests passed" || { echo "$failures cli test(s) failed"; exit 1; }
