#!/usr/bin/env bash
# The main job: set up, build, check the built-in Quental 2012 model and solve the default
# abduction (results in results/abduction-quental2012/, `girdle solve`'s default folder name).
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup-debian.sh"
bash "$root/scripts/build.sh"
"$root/build/girdle" model check quental2012
"$root/build/girdle" solve --model quental2012 --motion abduction --out "$root/results/abduction-quental2012"
