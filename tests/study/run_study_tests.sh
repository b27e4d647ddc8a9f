#!/usr/bin/env bash
# `girdle study` through the real binary: plan, run with 2 workers, statuses (ok / failed /
# timeout), resume after killing a run midway (the merged result must be byte-identical to an
# uninterrupted run's), merge and sensitivity. Usage: run_study_tests.sh GIRDLE
set -uo pipefail
girdle=$1
tmp=$(mktemp -d)
runner=""
cleanup() { [ -n "$runner" ] && kill -KILL "$runner" 2>/dev/null; rm -rf "$tmp"; }
trap cleanup EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# A short abduction (4 frames/s, 29 frames) keeps each solve well under a second.
"$girdle" motion abduction --rate 4 --out "$tmp/abd.sto" >/dev/null || { echo "FAIL: motion abduction"; exit 1; }
# Until the model variants (--set KEY=VALUE) are in, the subjects vary options `girdle solve`
# has: the reserve weight changes the solution, the body mass only the % BW outputs.
cat >"$tmp/pop.yaml" <<YAML
# A small sampled population (Latin hypercube)
name: test-pop
model: quental2012
motion: abd.sto
sampling: {method: latin-hypercube, count: 6, seed: 2}
inputs:
  --body-mass-kg: {uniform: [60, 100]}
  --reserve-weight: {uniform: [1.0e4, 1.0e6]}
outputs:
  curves: [reactions_N.GH_f, forces.DLTa, gh_stability.margin]
  at_elevation_deg: [30, 50, 70, 90]
timeout_s: 120
YAML

# plan: subject table, manifest with hashes, motions.json; a second plan into the same folder is refused.
"$girdle" study plan "$tmp/pop.yaml" -o "$tmp/A" >/dev/null || fail "study plan exited non-zero"
[ "$(wc -l <"$tmp/A/subjects.csv")" -eq 7 ] || fail "subjects.csv: $(cat "$tmp/A/subjects.csv")"
head -1 "$tmp/A/subjects.csv" | grep -q "^subject,motion,variant,--body-mass-kg,--reserve-weight$" || fail "subjects.csv header"
python3 - "$tmp/A" "$tmp/pop.yaml" <<'PY' || fail "manifest.json"
import hashlib, json, sys
d = sys.argv[1]
m = json.load(open(d + "/manifest.json"))
assert m["sampling"] == {"method": "latin-hypercube", "count": 6, "seed": 2}, m["sampling"]
assert m["girdle_version"] and m["subjects"] == 6, m
sha = lambda p: hashlib.sha256(open(p, "rb").read()).hexdigest()
assert m["sha256"]["subjects_csv"] == sha(d + "/subjects.csv")
assert m["sha256"]["study_file"] == sha(sys.argv[2])
assert len(m["sha256"]["model"]) == 64
mo = json.load(open(d + "/motions.json"))
(e,) = mo.values()
assert abs(e["elevation_deg"][0] - 13) < 0.5 and abs(e["elevation_deg"][-1] - 109) < 0.5, e["elevation_deg"][::7]
PY
"$girdle" study plan "$tmp/pop.yaml" -o "$tmp/A" 2>"$tmp/err.txt" && fail "a second plan into the same folder should fail"
grep -q "already holds a plan" "$tmp/err.txt" || fail "second plan: $(cat "$tmp/err.txt")"
cp -r "$tmp/A" "$tmp/B"   # the same plan, for the interrupted run

# A bad study file: exit 2, the key and the line.
printf 'sampling: {count: 3, seed: 1}\ninputs:\n  height_m: {uniform: [2.0, 1.4]}\n' >"$tmp/bad.yaml"
"$girdle" study plan "$tmp/bad.yaml" -o "$tmp/bad" 2>"$tmp/err.txt"
[ $? -eq 2 ] || fail "bad study file: exit code"
grep -q "bad.yaml line 3: key 'inputs.height_m.uniform'" "$tmp/err.txt" || fail "bad study file: $(cat "$tmp/err.txt")"

# A misspelt variant key or an out-of-range value is refused at plan time, naming the subject
# and the key (it used to plan, then fail every subject at run; issue 18).
printf 'model: quental2012\nmotion: abduction\nsubjects:\n  - {id: a, hand_lod_kg: 2}\n' >"$tmp/misspelt.yaml"
"$girdle" study plan "$tmp/misspelt.yaml" -o "$tmp/misspelt" 2>"$tmp/err.txt" && fail "a misspelt variant key should fail the plan"
grep -q "subject a: .*hand_lod_kg" "$tmp/err.txt" || fail "misspelt key: $(cat "$tmp/err.txt")"
[ ! -e "$tmp/misspelt" ] || fail "a refused plan should write nothing"
printf 'model: quental2012\nmotion: abduction\nsubjects:\n  - {id: b, rhythm_scale: -3}\n' >"$tmp/range.yaml"
"$girdle" study plan "$tmp/range.yaml" -o "$tmp/range" 2>"$tmp/err.txt" && fail "an out-of-range value should fail the plan"
grep -q "subject b: .*rhythm_scale" "$tmp/err.txt" || fail "out-of-range value: $(cat "$tmp/err.txt")"

# run: two workers, all ok; status table and result files.
"$girdle" study run "$tmp/A" --workers 2 2>"$tmp/runA.txt" || fail "study run A exited non-zero: $(cat "$tmp/runA.txt")"
grep -q "study: 6/6 solved (ok 6, acceptable 0, infeasible 0, failed 0, timeout 0; 0 done before)" "$tmp/runA.txt" || fail "run A progress: $(cat "$tmp/runA.txt")"
[ "$(grep -c ',ok,' "$tmp/A/status.csv")" -eq 6 ] || fail "status.csv: $(cat "$tmp/A/status.csv")"
[ "$(ls "$tmp/A/results" | grep -c '\.json$')" -eq 6 ] || fail "results: $(ls "$tmp/A/results")"
[ -z "$(ls "$tmp/A/work")" ] || fail "work/ not emptied: $(ls "$tmp/A/work")"
# A rerun of a complete run solves nothing.
"$girdle" study run "$tmp/A" --workers 2 2>"$tmp/rerun.txt" || fail "rerun exited non-zero"
grep -q "6 already done, 0 to solve" "$tmp/rerun.txt" || fail "rerun: $(cat "$tmp/rerun.txt")"
"$girdle" study merge "$tmp/A" >/dev/null || fail "merge A"

# Interrupted: kill the runner (SIGKILL, no chance to clean up) once two results exist; its
# solves die with it; the rerun solves only the rest.
"$girdle" study run "$tmp/B" --workers 2 --progress none 2>/dev/null &
runner=$!
for _ in $(seq 1 600); do
  [ "$(ls "$tmp/B/results" 2>/dev/null | grep -c '\.json$')" -ge 2 ] && break
  sleep 0.1
done
kill -KILL "$runner"
wait "$runner" 2>/dev/null  # bash reports the intended kill ("Killed") here
runner=""
done_before=$(ls "$tmp/B/results" | grep -c '\.json$')
[ "$done_before" -ge 2 ] && [ "$done_before" -lt 6 ] || fail "kill midway: $done_before results before the kill (want 2..5)"
sleep 0.5
pgrep -f -- "--out $tmp/B/work" >/dev/null && fail "solves of the killed run are still running"
mkdir -p "$tmp/B/work/s0001.999999"  # a work folder the killed run left (issue 18: they piled up)
"$girdle" study run "$tmp/B" --workers 2 2>"$tmp/runB.txt" || fail "resumed run exited non-zero"
grep -q "$done_before already done, $((6 - done_before)) to solve" "$tmp/runB.txt" || fail "resume: $(cat "$tmp/runB.txt")"
[ -z "$(ls "$tmp/B/work")" ] || fail "the resume should remove the killed run's work folders: $(ls "$tmp/B/work")"
"$girdle" study merge "$tmp/B" >/dev/null || fail "merge B"
for f in subjects.csv curves.csv status.csv; do
  cmp -s "$tmp/A/merged/$f" "$tmp/B/merged/$f" || fail "merged/$f of the resumed run differs from the uninterrupted run"
done

# Killed halfway through writing a file (SIGKILL, the partial file left half-written): the
# runner at its 3rd atomic write, each of its solves at their 3rd; the resumed run merges
# byte-identically to the uninterrupted one.
"$girdle" study plan "$tmp/pop.yaml" -o "$tmp/C" >/dev/null || fail "plan C"
GIRDLE_KILL_DURING_WRITE=3 "$girdle" study run "$tmp/C" --workers 2 --progress none >/dev/null 2>&1 &
runner=$!
wait "$runner" 2>/dev/null
[ $? -eq 137 ] || fail "the runner should have killed itself during a write"
runner=""
find "$tmp/C" -name '*.partial' | grep -q . || fail "no half-written partial file after the kill: $(find "$tmp/C" | head)"
"$girdle" study run "$tmp/C" --workers 2 2>"$tmp/runC.txt" || fail "run after a kill during a write: $(cat "$tmp/runC.txt")"
"$girdle" study merge "$tmp/C" >/dev/null || fail "merge C"
for f in subjects.csv curves.csv status.csv; do
  cmp -s "$tmp/A/merged/$f" "$tmp/C/merged/$f" || fail "merged/$f after a kill during a write differs from the uninterrupted run"
done

# The merged tables: documented columns, one curve row per frame, the % BW follows the mass.
python3 - "$tmp/A/merged" <<'PY' || fail "merged tables"
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1] + "/subjects.csv")))
assert len(rows) == 6 and all(r["status"] == "ok" for r in rows), rows
for key in ("peak_reaction_N.GH", "peak_reaction_BW.GH", "peak_force_N.DLTa", "min_gh_stability_margin",
            "reactions_N.GH_f@30deg", "reactions_N.GH_f@90deg", "gh_stability.margin@70deg"):
    assert key in rows[0], key
for r in rows:
    m = float(r["--body-mass-kg"])
    assert abs(float(r["peak_reaction_BW.GH"]) - float(r["peak_reaction_N.GH"]) / (m * 9.81) * 100) < 0.01 * float(r["peak_reaction_BW.GH"]), r
    assert 0 < float(r["reactions_N.GH_f@90deg"]) <= float(r["peak_reaction_N.GH"]) * (1 + 1e-9)
    # The whole deltoid's peak is at least any of its segments' and at most their sum.
    dlt = [float(r["peak_force_N." + s]) for s in ("DLTc", "DLTa", "DLTs")]
    whole = float(r["peak_muscle_force_N.deltoid"])
    assert max(dlt) * (1 - 1e-9) <= whole <= sum(dlt) * (1 + 1e-9), (dlt, whole)
curves = list(csv.DictReader(open(sys.argv[1] + "/curves.csv")))
assert len(curves) == 6 * 29, len(curves)
assert set(curves[0]) == {"subject", "time", "elevation_deg", "reactions_N.GH_f", "forces.DLTa", "gh_stability.margin"}, curves[0].keys()
peak = max(float(c["reactions_N.GH_f"]) for c in curves if c["subject"] == rows[0]["subject"])
assert abs(peak - float(rows[0]["peak_reaction_N.GH"])) < 1e-6 * peak, (peak, rows[0]["peak_reaction_N.GH"])
PY

# sensitivity: regress the GH force at each elevation on the two inputs.
"$girdle" study sensitivity "$tmp/A" --output reactions_N.GH_f >"$tmp/sens.txt" || fail "sensitivity: $(cat "$tmp/sens.txt")"
for ext in json csv svg; do [ -s "$tmp/A/sensitivity/reactions_N.GH_f.$ext" ] || fail "sensitivity .$ext missing"; done
python3 - "$tmp/A/sensitivity/reactions_N.GH_f.json" <<'PY' || fail "sensitivity json"
import json, sys
j = json.load(open(sys.argv[1]))
assert [r["elevation_deg"] for r in j["regressions"]] == [30, 50, 70, 90], j
for r in j["regressions"]:
    assert r["n"] == 6 and 0 <= r["r2"] <= 1, r
    c = r["coefficients"]["--body-mass-kg"]
    assert c["ci95"][0] <= c["standardised"] <= c["ci95"][1], c
PY
grep -q "<svg" "$tmp/A/sensitivity/reactions_N.GH_f.svg" || fail "sensitivity svg"
html="$tmp/A/sensitivity/reactions_N.GH_f.html"
[ "$(grep -c "<svg" "$html")" -eq 1 ] && grep -q "<th>R²</th>" "$html" && grep -q "reactions_N.GH_f@" "$html" ||
  fail "sensitivity report.html: plot and table expected"
"$girdle" study sensitivity "$tmp/A" --output nonsense 2>"$tmp/err.txt" && fail "unknown sensitivity output should fail"
grep -q "no output 'nonsense'" "$tmp/err.txt" || fail "sensitivity error: $(cat "$tmp/err.txt")"

# Statuses: a subject whose solve errors is 'failed' with the solver's message (a bad variant
# key no longer gets that far: the plan refuses it, above); a timeout is
# 'timeout'; both are solved again by a rerun; the run's exit code is 4.
cat >"$tmp/list.yaml" <<YAML
motion: abd.sto
subjects:
  - {id: good}
  - {id: bad_mode, --mode: sideways}
  - {id: tall, height_m: 1.9}          # a model variant: passed as --set height_m=1.9
YAML
"$girdle" study plan "$tmp/list.yaml" -o "$tmp/L" >/dev/null || fail "plan list"
"$girdle" study run "$tmp/L" --workers 2 2>"$tmp/runL.txt"
[ $? -eq 4 ] || fail "a run with a failed subject should exit 4"
grep -q '^good,ok,' "$tmp/L/status.csv" || fail "status good: $(cat "$tmp/L/status.csv")"
grep -q '^bad_mode,failed,.*sideways' "$tmp/L/status.csv" || fail "status bad_mode: $(cat "$tmp/L/status.csv")"
grep -q '^tall,ok,' "$tmp/L/status.csv" || fail "status tall: $(cat "$tmp/L/status.csv")"
[ -s "$tmp/L/results/bad_mode.log" ] || fail "the failed subject's log is not kept"
"$girdle" study merge "$tmp/L" >/dev/null || fail "merge L"
python3 - "$tmp/L/merged/subjects.csv" <<'PY' || fail "the height variant changes the GH force"
import csv, sys
rows = {r["subject"]: r for r in csv.DictReader(open(sys.argv[1]))}
assert rows["tall"]["height_m"] == "1.9" and rows["good"]["height_m"] == "", rows["tall"]
assert float(rows["tall"]["peak_reaction_N.GH"]) != float(rows["good"]["peak_reaction_N.GH"])
PY
"$girdle" study run "$tmp/L" --workers 1 2>"$tmp/runL2.txt"
grep -q "2 already done, 1 to solve" "$tmp/runL2.txt" || fail "rerun of failed: $(cat "$tmp/runL2.txt")"
printf 'motion: abd.sto\nsubjects:\n  - {id: one}\n  - {id: two, --body-mass-kg: 60}\n' >"$tmp/two.yaml"
"$girdle" study plan "$tmp/two.yaml" -o "$tmp/T" >/dev/null
"$girdle" study run "$tmp/T" --workers 2 --timeout-s 0.05 2>/dev/null
[ $? -eq 4 ] || fail "a run with timeouts should exit 4"
[ "$(grep -c ',timeout,' "$tmp/T/status.csv")" -eq 2 ] || fail "timeouts: $(cat "$tmp/T/status.csv")"
"$girdle" study merge "$tmp/T" | grep -q "timeout 2" || fail "merge should count the timeouts"

# slurm: the scripts (the real cluster test is run_slurm_test.sh).
"$girdle" study slurm "$tmp/A" --subjects-per-task 4 --partition debug >/dev/null || fail "study slurm"
grep -q "^#SBATCH --array=0-1$" "$tmp/A/slurm/array.sbatch" || fail "array.sbatch: $(cat "$tmp/A/slurm/array.sbatch")"
grep -q -- "--shard \"\$SLURM_ARRAY_TASK_ID\" --shards 2" "$tmp/A/slurm/array.sbatch" || fail "array.sbatch shard line"
grep -q "^#SBATCH --partition=debug$" "$tmp/A/slurm/merge.sbatch" || fail "merge.sbatch partition"
grep -q -- "--dependency=afterok:" "$tmp/A/slurm/submit.sh" || fail "submit.sh dependency"
# More shards than MaxArraySize allows: the shard size grows.
"$girdle" study slurm "$tmp/A" --subjects-per-task 1 --max-array-size 4 | grep -q "array of 3 tasks (2 subjects each)" ||
  fail "MaxArraySize is not respected"

if [ "$failures" -eq 0 ]; then echo "all study CLI tests passed"; else echo "$failures study CLI test(s) failed"; exit 1; fi
