#!/usr/bin/env bash
# The result folders a refactoring must leave byte-identical (issue 17): the default job, the
# built-in abduction at 100 Hz and OpenSim's arm26, solved by GIRDLE into OUT.
# Usage: scripts/result-snapshot.sh GIRDLE OUT; then scripts/compare-result-folders.py OLD NEW.
set -euo pipefail
girdle=$1
out=$2
src=$(cd "$(dirname "$0")/.." && pwd)
rm -rf "$out"
mkdir -p "$out"
"$girdle" solve --model quental2012 --motion abduction --out "$out/default" --quiet
"$girdle" motion abduction --rate 100 --out "$out/abd100.sto" >/dev/null
"$girdle" solve --model quental2012 --motion "$out/abd100.sto" --out "$out/hz100" --quiet
arm="$src/tests/data/opensim-arm26"
"$girdle" solve --model "$arm/arm26.osim" --motion "$arm/arm26_InverseKinematics.mot" --objective activation2 \
  --out "$out/arm26" --quiet
