#!/usr/bin/env bash
# `girdle study slurm` on a real Slurm: starts a single-node cluster (munged, slurmctld, slurmd
# from Debian, all on localhost, in a temporary folder with its own slurm.conf and munge key,
# on free ports), submits a 4-subject job array (one subject per task) and its afterok merge
# job, and checks that the merged result equals a local 2-worker run's, byte for byte. The
# daemons are stopped by their PIDs. Exit 77 (skipped, with the reason) only when Slurm cannot
# be started here; a job that fails once Slurm runs is a failure.
# Usage: run_slurm_test.sh GIRDLE
set -uo pipefail
girdle=$(readlink -f "$1")
tmp=$(mktemp -d)
pids=()
stop_daemons() {
  local p
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null; done
  for p in "${pids[@]}"; do
    for _ in $(seq 1 50); do kill -0 "$p" 2>/dev/null || break; sleep 0.1; done
    kill -KILL "$p" 2>/dev/null
  done
  pids=()
}
cleanup() { stop_daemons; rm -rf "$tmp"; }
trap cleanup EXIT
skip() {
  echo "SKIPPED: Slurm cannot start here: $*"
  for log in "$tmp"/*.log; do [ -f "$log" ] && { echo "--- $log"; tail -5 "$log"; }; done
  exit 77
}

for bin in munged slurmctld slurmd sbatch squeue scontrol; do
  command -v "$bin" >/dev/null || [ -x "/usr/sbin/$bin" ] || skip "$bin is not installed (scripts/setup-debian.sh installs munge, slurmctld, slurmd, slurm-client)"
done
export PATH="$PATH:/usr/sbin"
free_port() { python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
ctld_port=$(free_port)
slurmd_port=$(free_port)
host=$(hostname -s)

# munge: its own key and socket.
head -c 1024 /dev/urandom >"$tmp/munge.key"
chmod 600 "$tmp/munge.key"
chmod 700 "$tmp"
munged -F --force --socket="$tmp/munge.sock" --key-file="$tmp/munge.key" --pid-file="$tmp/munged.pid" \
  --log-file="$tmp/munged.log" --seed-file="$tmp/munged.seed" >>"$tmp/munged.log" 2>&1 &
pids+=($!)
for _ in $(seq 1 50); do [ -S "$tmp/munge.sock" ] && break; sleep 0.1; done
[ -S "$tmp/munge.sock" ] || skip "munged did not start"

mkdir -p "$tmp/state" "$tmp/spool"
cat >"$tmp/slurm.conf" <<CONF
ClusterName=girdletest
SlurmctldHost=$host(127.0.0.1)
SlurmUser=$(id -un)
SlurmdUser=root
SlurmctldPort=$ctld_port
SlurmdPort=$slurmd_port
AuthType=auth/munge
AuthInfo=socket=$tmp/munge.sock
CredType=cred/munge
StateSaveLocation=$tmp/state
SlurmdSpoolDir=$tmp/spool
SlurmctldPidFile=$tmp/slurmctld.pid
SlurmdPidFile=$tmp/slurmd.pid
SlurmctldLogFile=$tmp/slurmctld.log
SlurmdLogFile=$tmp/slurmd.log
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
JobAcctGatherType=jobacct_gather/none
AccountingStorageType=accounting_storage/none
SchedulerType=sched/builtin
SelectType=select/cons_tres
SelectTypeParameters=CR_CPU
MpiDefault=none
ReturnToService=2
SlurmdTimeout=60
NodeName=girdlenode NodeAddr=127.0.0.1 NodeHostname=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=girdlenode Default=YES MaxTime=INFINITE State=UP
CONF
export SLURM_CONF="$tmp/slurm.conf"
slurmctld -D -i -f "$tmp/slurm.conf" >>"$tmp/slurmctld.log" 2>&1 &
pids+=($!)
slurmd -D -N girdlenode -f "$tmp/slurm.conf" >>"$tmp/slurmd.log" 2>&1 &
pids+=($!)
up=0
for _ in $(seq 1 100); do
  if sinfo -h -N -o "%N %t" 2>/dev/null | grep -Eq "^girdlenode (idle|mix|alloc)"; then up=1; break; fi
  for p in "${pids[@]}"; do kill -0 "$p" 2>/dev/null || skip "a Slurm daemon exited at start"; done
  sleep 0.2
done
[ "$up" -eq 1 ] || skip "the node did not come up: $(sinfo -h -N 2>&1)"
echo "single-node Slurm up: slurmctld port $ctld_port, slurmd port $slurmd_port"

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
"$girdle" motion abduction --rate 4 --out "$tmp/abd.sto" >/dev/null || { echo "FAIL: motion abduction"; exit 1; }
cat >"$tmp/pop.yaml" <<YAML
name: slurm-test
motion: abd.sto
sampling: {method: latin-hypercube, count: 4, seed: 3}
inputs:
  --body-mass-kg: {uniform: [60, 100]}
  --reserve-weight: {uniform: [1.0e4, 1.0e6]}
outputs:
  curves: [reactions_N.GH_f, forces.DLTa]
  at_elevation_deg: [30, 90]
timeout_s: 120
YAML
"$girdle" study plan "$tmp/pop.yaml" -o "$tmp/local" >/dev/null || fail "plan"
cp -r "$tmp/local" "$tmp/cluster"
"$girdle" study run "$tmp/local" --workers 2 --progress none || fail "local run"
"$girdle" study merge "$tmp/local" >/dev/null || fail "local merge"

"$girdle" study slurm "$tmp/cluster" --subjects-per-task 1 --time 10 >/dev/null || fail "study slurm"
grep -q "^#SBATCH --array=0-3$" "$tmp/cluster/slurm/array.sbatch" || fail "array.sbatch: $(grep SBATCH "$tmp/cluster/slurm/array.sbatch")"
submitted=$("$tmp/cluster/slurm/submit.sh") || fail "submit.sh: $submitted"
echo "$submitted"
for _ in $(seq 1 1500); do
  [ -z "$(squeue -h 2>/dev/null)" ] && break
  sleep 0.2
done
[ -z "$(squeue -h 2>/dev/null)" ] || fail "jobs still queued after 300 s: $(squeue 2>&1)"
for t in 0 1 2 3; do
  [ -f "$tmp/cluster/status-shard-$t.csv" ] || fail "array task $t wrote no status: $(cat "$tmp/cluster/slurm/logs/task-$t.out" 2>&1)"
done
[ -f "$tmp/cluster/merged/subjects.csv" ] || fail "the merge job did not run: $(cat "$tmp/cluster/slurm/logs/merge.out" 2>&1)"
for f in subjects.csv curves.csv; do
  cmp -s "$tmp/local/merged/$f" "$tmp/cluster/merged/$f" || fail "merged/$f from Slurm differs from the local 2-worker run"
done
[ "$(grep -c ',ok,' "$tmp/cluster/merged/status.csv")" -eq 4 ] || fail "status: $(cat "$tmp/cluster/merged/status.csv")"

if [ "$failures" -eq 0 ]; then echo "Slurm job array and merge agree with the local run"; else
  for log in "$tmp"/slurmctld.log "$tmp"/slurmd.log; do echo "--- $log"; tail -20 "$log"; done
  exit 1
fi
