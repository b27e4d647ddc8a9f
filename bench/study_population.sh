#!/usr/bin/env bash
# Throughput of `girdle study run`: a population of the default abduction with seed 002's four
# inputs (examples/studies/seed002_population.yaml, 1000 subjects) on N worker processes,
# against a single solve of the base subject timed in the same run. Needs the model variants
# (--set height_m=..., rhythm_scale, head_radius_mm, ahi_mm).
#
#   bash bench/study_population.sh [GIRDLE] [COUNT] [WORKERS] [OUT]
#   (defaults: build/girdle 1000 2 a new folder under /tmp)
#   STUDY=other.yaml bash bench/study_population.sh ...   # another study file ("  count: 1000" line)
#
# Prints and writes OUT/benchmark.json: subjects per minute, the ideal rate (WORKERS single
# solves in parallel) and the ratio of the two; the population's statuses; the sensitivity of
# the GH force at 30, 50, 70, 90° (seed 002's Fig. 5).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
girdle=$(readlink -f "${1:-$here/build/girdle}")
count=${2:-1000}
workers=${3:-2}
out=${4:-$(mktemp -d /tmp/girdle-study-bench.XXXXXX)}
mkdir -p "$out"
now() { echo "$EPOCHREALTIME"; }   # bash 5
span() { python3 -c "import sys; print(float(sys.argv[2]) - float(sys.argv[1]))" "$1" "$2"; }

study=${STUDY:-$here/examples/studies/seed002_population.yaml}

# One solve of the base model and default abduction (the median of three), as a worker runs it.
singles=()
for i in 1 2 3; do
  t0=$(now)
  "$girdle" solve --out "$out/single" --no-report --quiet --progress none >/dev/null
  singles+=("$(span "$t0" "$(now)")")
done
single=$(printf '%s\n' "${singles[@]}" | sort -g | sed -n 2p)
rm -rf "$out/single"

sed "s/^  count: 1000$/  count: $count/" "$study" >"$out/study.yaml"
grep -q "^  count: $count$" "$out/study.yaml" || { echo "could not set the count in the study file"; exit 1; }
rm -rf "$out/run"
"$girdle" study plan "$out/study.yaml" -o "$out/run" >/dev/null
t0=$(now)
"$girdle" study run "$out/run" --workers "$workers" --progress none || true   # exit 4: some subjects failed
elapsed=$(span "$t0" "$(now)")
"$girdle" study merge "$out/run"
"$girdle" study sensitivity "$out/run" --output reactions_N.GH_f || true

python3 - "$out" "$count" "$workers" "$single" "$elapsed" <<'PY'
import csv, json, os, sys
out, count, workers, single, elapsed = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4]), float(sys.argv[5])
status = {}
for r in csv.DictReader(open(os.path.join(out, "run", "merged", "status.csv"))):
    status[r["status"]] = status.get(r["status"], 0) + 1
rate = count / elapsed * 60.0
ideal = workers * 60.0 / single
j = {"subjects": count, "workers": workers, "cpus": os.cpu_count(), "elapsed_s": round(elapsed, 1),
     "subjects_per_minute": round(rate, 1), "single_solve_s": round(single, 3),
     "ideal_subjects_per_minute": round(ideal, 1), "ratio_to_ideal": round(rate / ideal, 3), "statuses": status,
     "projected_1000_subjects_min": round(1000 / rate, 1)}
json.dump(j, open(os.path.join(out, "benchmark.json"), "w"), indent=2)
print(json.dumps(j, indent=2))
PY
echo "run folder: $out/run"
