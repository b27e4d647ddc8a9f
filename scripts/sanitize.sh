#!/usr/bin/env bash
# The whole test suite under AddressSanitizer (with LeakSanitizer) and UndefinedBehaviorSanitizer
# (issue 18), in build-sanitize/: any report fails the run. The Python module is left out (a
# sanitized extension needs the runtime preloaded into the interpreter); the CLI, study, report
# and OpenSim tests run the sanitized girdle binary. Leaks that belong to third-party libraries
# are suppressed by name in scripts/lsan.supp, each with its reason. Takes about 30 min on 2 cores.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
bash "$root/scripts/setup-debian.sh"
build="$root/build-sanitize"
flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=None -DCMAKE_CXX_FLAGS="$flags" \
  -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined" -DCMAKE_SHARED_LINKER_FLAGS="-fsanitize=address,undefined" \
  -DGIRDLE_BUILD_PYTHON=OFF -DGIRDLE_BUILD_BENCH=OFF -DGIRDLE_TEST_TIMEOUT_SCALE=4 >/dev/null
cmake --build "$build" -j "$(nproc)"
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0:exitcode=99:strict_string_checks=1:detect_stack_use_after_return=1"
export LSAN_OPTIONS="suppressions=$root/scripts/lsan.supp:print_suppressions=0"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:exitcode=98"
cd "$build"
# The Python tests are not built here; the install test builds an unsanitized example against
# the sanitized library and is left out too.
ctest --output-on-failure -j "$(nproc)" --timeout 3600 -E "python_|cpp_install_example"
