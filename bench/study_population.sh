#!/usr/bin/env bash
# Throughput of `girdle study run`: a population of the default abduction with seed 002's four
# inputs (examples/studies/seed002_population.yaml, 1000 subjects) on N worker processes,
# against a single solve of the base model timed in the same run. Needs the model variants
# (--set height_m=..., rhythm_scale, head_radius_mm, ahi_mm).
#
#   bash bench/study_population.sh [GIRDLE] [COUNT] [WORKERS] [OUT]
#   (defaults: build/girdle 1000 2 a new folder under /tmp)
#   STUDY=other.yaml bash bench/study_population.sh ...   # another study file ("  count: 1000" line)
#
# Prints and writes OUT/benchmark.json: wall time and subjects per minute; the ideal rate
# (WORKERS single solves at a time, back to back) and the ratio of the two; CPU seconds per
# subject against a single solve's (less sensitive to other load on the machine); the
# population's statuses; and the sensitivity of the GH force at 30, 50, 70, 90° (seed 002's Fig. 5).
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
girdle=$(readlink -f "${1:-$here/build/girdle}")
count=${2:-1000}
workers=${3:-2}
out=${4:-$(mktemp -d /tmp/girdle-study-bench.XXXXXX)}
study=${STUDY:-$here/examples/studies/seed002_population.yaml}
mkdir -p "$out"
sed "s/^  count: 1000$/  count: $count/" "$study" >"$out/study.yaml"
grep -q "^  count: $count$" "$out/study.yaml" || { echo "could not set the count in $study"; exit 1; }
rm -rf "$out/run"

python3 - "$girdle" "$out" "$count" "$workers" <<'PY'
import csv, json, os, resource, statistics, subprocess, sys, time
girdle, out, count, workers = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])

def timed(args, check=True):
    """Wall seconds and CPU seconds (user + sys of the children) of one command."""
    r0 = resource.getrusage(resource.RUSAGE_CHILDREN)
    t0 = time.perf_counter()
    p = subprocess.run(args)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_CHILDREN)
    if check and p.returncode != 0:
        sys.exit(f"{' '.join(args)} exited {p.returncode}")
    return wall, (r1.ru_utime - r0.ru_utime) + (r1.ru_stime - r0.ru_stime), p.returncode

# The base model's default abduction, as a worker runs it (median of three).
singles = [timed([girdle, "solve", "--out", os.path.join(out, "single"), "--no-report", "--quiet", "--progress", "none"])
           for _ in range(3)]
single_wall = statistics.median(s[0] for s in singles)
single_cpu = statistics.median(s[1] for s in singles)
run = os.path.join(out, "run")
subprocess.run([girdle, "study", "plan", os.path.join(out, "study.yaml"), "-o", run], check=True, stdout=subprocess.DEVNULL)
wall, cpu, rc = timed([girdle, "study", "run", run, "--workers", str(workers)], check=False)
if rc not in (0, 4):  # 4: the run went through, some subjects failed
    sys.exit(f"study run exited {rc}")
subprocess.run([girdle, "study", "merge", run], check=True)
subprocess.run([girdle, "study", "sensitivity", run, "--output", "reactions_N.GH_f"])
status = {}
for r in csv.DictReader(open(os.path.join(run, "merged", "status.csv"))):
    status[r["status"]] = status.get(r["status"], 0) + 1
rate = count / wall * 60.0
ideal = workers * 60.0 / single_wall
j = {"subjects": count, "workers": workers, "cpus": os.cpu_count(), "load_average_1min_after": os.getloadavg()[0],
     "elapsed_s": round(wall, 1), "subjects_per_minute": round(rate, 1),
     "single_solve_s": round(single_wall, 3), "ideal_subjects_per_minute": round(ideal, 1),
     "ratio_to_ideal": round(rate / ideal, 3),
     "cpu_s_per_subject": round(cpu / count, 3), "single_solve_cpu_s": round(single_cpu, 3),
     "projected_1000_subjects_min": round(1000 / rate, 1), "statuses": status}
json.dump(j, open(os.path.join(out, "benchmark.json"), "w"), indent=2)
print(json.dumps(j, indent=2))
print("run folder:", run)
PY
