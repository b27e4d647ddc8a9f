#!/usr/bin/env bash
# `cmake --install` of the C++ package into a temporary prefix, then the example program of
# examples/cpp built against it with find_package(girdle) and run.
# Usage: run_install_test.sh BUILD_DIR SOURCE_DIR
set -euo pipefail
build=$1
src=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cmake --install "$build" --prefix "$tmp/prefix" --component cpp >/dev/null
for f in lib/libgirdle.a include/girdle/optim/sharing_analysis.hpp include/girdle/pipeline/solve_request.hpp lib/cmake/girdle/girdleConfig.cmake; do
  [ -e "$tmp/prefix/$f" ] || { echo "FAIL: the install lacks $f"; exit 1; }
done
# A layer's internals (the Ipopt adapter, the wrapping kernels) are not part of the package.
for f in include/girdle/optim/ipopt_adapter.hpp include/girdle/geometry/sphere_wrap.hpp; do
  [ ! -e "$tmp/prefix/$f" ] || { echo "FAIL: the install holds the internal header $f"; exit 1; }
done
cmake -S "$src/examples/cpp" -B "$tmp/example" -DCMAKE_PREFIX_PATH="$tmp/prefix" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$tmp/example" -j2 >/dev/null
out=$("$tmp/example/abduction_summary")
echo "$out"
echo "$out" | grep -q "^intact .*status optimal" || { echo "FAIL: intact solve"; exit 1; }
echo "$out" | grep -q "^without SUPR .*status optimal" || { echo "FAIL: solve without SUPR"; exit 1; }
echo "install test passed"
