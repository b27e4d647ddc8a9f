#!/usr/bin/env bash
# Headless-browser test of the report: solve the default abduction, write report.html, load it
# in Debian's chromium, and check that every <svg> of the file is in the rendered DOM, the page
# logged no JavaScript or console errors, and a screenshot was taken.
# Usage: run_browser_test.sh GIRDLE [SCREENSHOT.png]. Exit 77 (ctest: skipped) only when
# chromium is missing or cannot start at all.
set -uo pipefail
girdle=$1
shot=${2:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium is not installed (apt-get install -y chromium; scripts/setup-debian.sh lists it)"
  exit 77
fi
chrome() {
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --no-first-run --user-data-dir="$tmp/profile" "$@"
}
if ! chrome --dump-dom about:blank >"$tmp/blank.html" 2>"$tmp/blank.err" || ! grep -qi "<html" "$tmp/blank.html"; then
  echo "SKIP: chromium is installed but cannot run headless here:"
  tail -5 "$tmp/blank.err"
  exit 77
fi

failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

"$girdle" solve --quiet --out "$tmp/r" || { echo "FAIL: girdle solve exited non-zero"; exit 1; }
html="$tmp/r/report.html"
[ -s "$html" ] || { echo "FAIL: solve did not write report.html"; exit 1; }

# Self-contained: nothing fetched from the network, no scripts.
external=$(grep -o 'https\?://[^"]*' "$html" | grep -v '^http://www.w3.org/2000/svg$' | sort -u)
[ -z "$external" ] || fail "external references: $external"
grep -qi "<script" "$html" && fail "the report has a <script>"

chrome --dump-dom "file://$html" >"$tmp/dom.html" 2>"$tmp/dom.err" || fail "chromium --dump-dom exited non-zero"
in_file=$(grep -o "<svg" "$html" | wc -l)
in_dom=$(grep -o "<svg" "$tmp/dom.html" | wc -l)
[ "$in_file" -ge 10 ] || fail "only $in_file <svg> in the report"
[ "$in_dom" -eq "$in_file" ] || fail "$in_dom <svg> in the rendered DOM, $in_file in the file"
grep -q 'id="glenoid"' "$tmp/dom.html" || fail "the rendered DOM lacks the glenoid section"

# Console messages go to stderr as "CONSOLE(...)" lines; a page without scripts has none.
png=${shot:-$tmp/shot.png}
chrome --enable-logging=stderr --v=0 --screenshot="$png" --window-size=1400,4000 "file://$html" >"$tmp/shot.out" 2>"$tmp/shot.err" ||
  fail "chromium --screenshot exited non-zero"
if grep -E "CONSOLE|Uncaught|SyntaxError|ReferenceError|TypeError" "$tmp/shot.err" "$tmp/dom.err"; then
  fail "the page logged console or JavaScript messages (above)"
fi
[ -s "$png" ] && [ "$(head -c 4 "$png" | tail -c 3)" = "PNG" ] || fail "no PNG screenshot at $png"

[ "$failures" -eq 0 ] && echo "browser test passed ($in_dom svg rendered; screenshot $png)" || { echo "$failures browser check(s) failed"; exit 1; }
