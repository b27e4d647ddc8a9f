#!/usr/bin/env bash
# `girdle id`, `girdle paths --moment-arms` and the moment_arms and isb_angles tables of a
# solve, through the real binary: usage: run_outputs_tests.sh GIRDLE SRC_DIR
set -uo pipefail
girdle=$(realpath "$1")
src=$(realpath "$2")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
data="$src/tests/data/opensim-arm26"

# RMS (N - 1 form, as OpenSim's testID) of a girdle ID CSV against OpenSim's standard .sto.
rms_vs_std() {
  python3 - "$1" "$data/ID/std_arm26_InverseDynamics.sto" <<'PY'
import csv, math, sys
ours = list(csv.DictReader(open(sys.argv[1])))
lines = open(sys.argv[2]).read().splitlines()
i = lines.index("endheader")
labels = lines[i + 1].split()
std = [dict(zip(labels, map(float, l.split()))) for l in lines[i + 2:] if l.strip()]
assert len(ours) == 121, len(ours)
for col in ("r_shoulder_elev_moment", "r_elbow_flex_moment"):
    s = 0.0
    for row in ours:
        t = float(row["time"])
        ref = min(std, key=lambda r: abs(r["time"] - t))
        assert abs(ref["time"] - t) < 1e-9, t
        s += (float(row[col]) - ref[col]) ** 2
    rms = math.sqrt(s / (len(ours) - 1))
    print(f"  {col}: RMS {rms:.2e} N m")
    assert rms < 1e-2, (col, rms)
PY
}

# OpenSim's ID tool setup, copied elsewhere and run from another folder: its paths (model,
# coordinates, results_directory) resolve against the setup file, its output keeps its name.
cp -r "$data" "$tmp/arm26"
if (cd "$tmp" && "$girdle" id --setup arm26/ID/arm26_Setup_InverseDynamics.xml >"$tmp/id_tool.txt"); then
  [ -s "$tmp/arm26/ID/Results/arm26_InverseDynamics.sto" ] || fail "id --setup: no Results/arm26_InverseDynamics.sto beside the setup"
  rms_vs_std "$tmp/arm26/ID/Results/arm26_InverseDynamics.csv" || fail "id --setup (ID tool) differs from OpenSim"
else
  fail "id --setup ID/arm26_Setup_InverseDynamics.xml exited non-zero: $(cat "$tmp/id_tool.txt")"
fi
# The top-level setup: <AnalyzeTool> as the root element (no <OpenSimDocument>), an
# InverseDynamics analysis. It used to be refused as "not an OpenSim document".
if "$girdle" id --setup "$data/arm26_Setup_InverseDynamics.xml" --out "$tmp/id_analyze" >"$tmp/id_analyze.txt" 2>&1; then
  rms_vs_std "$tmp/id_analyze/inverse_dynamics.csv" || fail "id --setup (AnalyzeTool) differs from OpenSim"
else
  fail "id --setup arm26_Setup_InverseDynamics.xml: $(cat "$tmp/id_analyze.txt")"
fi
# The same from --model and --motion (OpenSim's 6 Hz low-pass and time range given explicitly).
"$girdle" id --model "$data/ID/arm26.osim" --motion "$data/arm26_InverseKinematics.mot" --lowpass-hz 6 \
  --time-range 0 1 --out "$tmp/id_explicit" --format csv >/dev/null || fail "id --model --motion exited non-zero"
rms_vs_std "$tmp/id_explicit/inverse_dynamics.csv" || fail "id --model --motion differs from OpenSim"
[ ! -e "$tmp/id_explicit/inverse_dynamics.sto" ] || fail "id --format csv wrote a .sto"
# A static-optimisation setup is named as such.
"$girdle" id --setup "$data/arm26_Setup_StaticOptimization.xml" --out "$tmp/id_so" 2>"$tmp/id_so.txt" && fail "id accepted an SO setup"
grep -q "no active <InverseDynamics>" "$tmp/id_so.txt" || fail "id SO setup message: $(cat "$tmp/id_so.txt")"

# The Quental model: the arm's five generalised forces along the default abduction.
if "$girdle" id --out "$tmp/id_quental" >"$tmp/id_quental.txt"; then
  python3 - "$tmp/id_quental/inverse_dynamics.csv" <<'PY' || fail "id quental2012 values"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 141, len(rows)
assert list(rows[0].keys()) == ["time", "gh_plane_of_elevation_moment", "gh_elevation_moment",
                                "gh_axial_rotation_moment", "elbow_flexion_moment", "forearm_rotation_moment"], rows[0].keys()
# Holding the arm up takes a positive elevation moment that grows with elevation.
e = [float(r["gh_elevation_moment"]) for r in rows]
assert min(e) > 0 and e[100] > e[0], (e[0], e[100])
PY
else
  fail "id (quental2012, abduction) exited non-zero"
fi

# paths --moment-arms: one table per coordinate, every segment a column.
if "$girdle" paths --out "$tmp/paths" --moment-arms >/dev/null; then
  for c in gh_plane_of_elevation gh_elevation gh_axial_rotation elbow_flexion forearm_rotation; do
    [ -s "$tmp/paths_moment_arm_$c.sto" ] && [ -s "$tmp/paths_moment_arm_$c.csv" ] || fail "paths --moment-arms: no table for $c"
  done
  python3 - "$tmp/paths_moment_arm_gh_elevation.csv" "$tmp/paths_moment_arm_elbow_flexion.csv" <<'PY' || fail "paths --moment-arms values"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert len(rows) == 141 and len(rows[0]) == 38, (len(rows), len(rows[0]))
assert float(rows[70]["DLTa"]) > 0.005, rows[70]["DLTa"]     # the acromial (middle) deltoid elevates
elbow = list(csv.DictReader(open(sys.argv[2])))
assert float(elbow[70]["BICl"]) > 0.005 and float(elbow[70]["TRClg"]) < 0, (elbow[70]["BICl"], elbow[70]["TRClg"])
PY
else
  fail "paths --moment-arms exited non-zero"
fi
# An OpenSim model about its own coordinates, from its coordinates file.
if "$girdle" paths --model "$data/arm26.osim" --motion "$data/arm26_InverseKinematics.mot" --out "$tmp/arm26_paths" \
  --moment-arms --format csv >/dev/null; then
  python3 - "$tmp/arm26_paths_moment_arm_r_elbow_flex.csv" <<'PY' || fail "arm26 moment arms"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
assert all(float(r["BIClong"]) > 0 and float(r["TRIlong"]) < 0 for r in rows)  # OpenSim's sign, r = -dL/dq
PY
else
  fail "paths --model arm26.osim --moment-arms exited non-zero"
fi

# A solve's folder has moment_arms and isb_angles.
if "$girdle" solve --out "$tmp/solve" --no-report --quiet; then
  python3 - "$tmp/solve" <<'PY' || fail "solve: moment_arms / isb_angles"
import csv, sys, os
d = sys.argv[1]
for name in ("moment_arms", "isb_angles"):
    assert os.path.getsize(os.path.join(d, name + ".sto")) > 0, name
m = list(csv.DictReader(open(os.path.join(d, "moment_arms.csv"))))
assert len(m) == 141 and len(m[0]) == 1 + 37 * 5, len(m[0])
assert float(m[70]["DLTa_gh_elevation"]) > 0.005
a = list(csv.DictReader(open(os.path.join(d, "isb_angles.csv"))))
assert len(a[0]) == 16, list(a[0])
# HT elevation (ISB b, negative) from about -13 to about -109 deg over the default abduction.
ht = [float(r["isb_ht_x_deg"]) for r in a]
assert abs(ht[0] + 13) < 1.5 and abs(ht[-1] + 109) < 1.5, (ht[0], ht[-1])
PY
else
  fail "solve exited non-zero"
fi

if [ "$failures" -ne 0 ]; then
  echo "$failures output test(s) failed"
  exit 1
fi
echo "all output tests passed"
