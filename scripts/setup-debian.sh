#!/usr/bin/env bash
# Installs what girdle needs on Debian 12 (as root), skipping apt entirely when everything
# is already there.
set -euo pipefail
packages=(
  cmake make g++ pkg-config python3
  libeigen3-dev coinor-libipopt-dev libsuitesparse-dev libfcl-dev
  liblapack-dev  # band Cholesky of the KKT solver (optim/schur_kkt_solver.cpp)
  libopenblas0-serial  # optimised single-threaded BLAS for MUMPS's dense fronts (docs/sharing-problem.md §8)
  libyaml-cpp-dev nlohmann-json3-dev libcli11-dev libpugixml-dev
  python3-dev pybind11-dev python3-numpy python3-pytest
  googletest libgtest-dev libbenchmark-dev
  chromium  # headless browser for the report test (tests/report/run_browser_test.sh)
  munge slurmctld slurmd slurm-client  # the single-node Slurm of tests/study/run_slurm_test.sh
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if ((${#missing[@]})); then
  echo "girdle setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
