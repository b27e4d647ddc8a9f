#!/usr/bin/env bash
# Fuzzes girdle's readers with libFuzzer (issue 18): each of fuzz/CMakeLists.txt's readers for
# SECONDS (default 600) from the hostile corpus of its kind (tests/data/hostile/), under
# AddressSanitizer and UndefinedBehaviorSanitizer, one input at most 10 s and 2 GB. A finding
# is written to fuzz/findings/<reader>-crash-*, -timeout-*, -oom-* or -leak-*: reproduce it
# with build-fuzz/fuzz/fuzz_<reader> FILE, fix it, and add the file to the hostile corpus.
#
#   bash scripts/fuzz.sh [SECONDS] [READER ...]    (readers: default all; JOBS=2 runs two at once)
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
seconds=${1:-600}
shift || true
bash "$root/scripts/setup-debian.sh"
for p in clang libclang-rt-14-dev; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
    { apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev; break; }
done
declare -A kind=([model_yaml]=model [osim]=osim [storage]=motion [angles]=mot [markers_trc]=trc
                 [markers_csv]=markers_csv [measured_load]=load [study]=study [setup]=setup [emg]=emg)
readers=("$@")
((${#readers[@]})) || readers=(model_yaml osim storage angles markers_trc markers_csv measured_load study setup emg)
build="$root/build-fuzz"
flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" \
  -DGIRDLE_BUILD_FUZZ=ON -DGIRDLE_BUILD_TESTS=OFF -DGIRDLE_BUILD_BENCH=OFF -DGIRDLE_BUILD_PYTHON=OFF >/dev/null
cmake --build "$build" -j "$(nproc)" --target "${readers[@]/#/fuzz_}"
mkdir -p "$root/fuzz/findings"
export ASAN_OPTIONS="detect_leaks=1" LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
fuzz_one() {
  local r=$1 corpus="$build/corpus/$1"
  mkdir -p "$corpus"
  local log="$build/fuzz-$r.log"
  if "$build/fuzz/fuzz_$r" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len=262144 \
      -artifact_prefix="$root/fuzz/findings/$r-" "$corpus" "$root/tests/data/hostile/${kind[$r]}" >"$log" 2>&1; then
    echo "$r: ${seconds} s, no finding ($(grep -o 'cov: [0-9]*' "$log" | tail -1), $(ls "$corpus" | wc -l) corpus inputs)"
  else
    echo "$r: FINDING after $(grep -o '#[0-9]*' "$log" | tail -1) runs: $(grep -m1 -E 'ERROR|SUMMARY|timeout|out-of-memory' "$log")"
    return 1
  fi
}
status=0
jobs=${JOBS:-1}
for r in "${readers[@]}"; do
  if ((jobs > 1)); then
    fuzz_one "$r" &
    while (($(jobs -rp | wc -l) >= jobs)); do wait -n || status=1; done
  else
    fuzz_one "$r" || status=1
  fi
done
wait || status=1
exit $status
