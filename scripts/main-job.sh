#!/usr/bin/env bash
# The main job: set up, build, and check the built-in Quental 2012 model.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup-debian.sh"
bash "$root/scripts/build.sh"
"$root/build/girdle" model check quental2012
