#!/usr/bin/env bash
# Headless-browser test of the report and the 3-D view: solve the default abduction, write
# report.html, load it in Debian's chromium, and check that every <svg> of the file is in the
# rendered DOM, the page logged no JavaScript or console errors, and a screenshot was taken; then
# the 3-D view (report/view_script.hpp) of the report and of `girdle view` pages: its self-test
# (#selftest) must find the canvas drawn (pixels that differ from the background) and changed
# by moving the slider to the middle frame, with no console error. `girdle view`'s arguments are
# checked first, without a browser.
# Usage: run_browser_test.sh GIRDLE [SCREENSHOT.png [VIEW_SHOT_DIR]]: VIEW_SHOT_DIR receives
# view-start.png, view-middle.png and view-end.png of the report's view. Exit 77 (ctest:
# skipped) only when chromium is missing or cannot start at all.
set -uo pipefail
girdle=$1
shot=${2:-}
view_shots=${3:-}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# ---- girdle view without a browser: the pages it writes and its errors ----
"$girdle" solve --quiet --out "$tmp/r" || { echo "FAIL: girdle solve exited non-zero"; exit 1; }
[ -s "$tmp/r/view.json" ] || fail "solve did not write view.json"
"$girdle" view --quiet "$tmp/r" --out "$tmp/view-result.html" || fail "girdle view RESULT exited non-zero"
"$girdle" view --quiet abduction --out "$tmp/view-motion.html" || fail "girdle view abduction exited non-zero"
"$girdle" view --quiet abduction --results "$tmp/r" --out "$tmp/view-tables.html" || fail "girdle view --results exited non-zero"
grep -q '"activation":' "$tmp/view-result.html" || fail "the view of a result folder has no activations"
grep -q '"activation":' "$tmp/view-motion.html" && fail "the view of a bare motion has activations"
grep -q '"gh":' "$tmp/view-tables.html" || fail "the view coloured by result tables has no GH force"
"$girdle" solve --quiet --no-report --out "$tmp/bare" || fail "girdle solve --no-report exited non-zero"
if "$girdle" view "$tmp/bare" --out "$tmp/x.html" 2>"$tmp/bare.err"; then
  fail "girdle view of a folder without view.json succeeded"
fi
grep -q "no view.json" "$tmp/bare.err" || fail "no 'no view.json' in: $(cat "$tmp/bare.err")"
[ -e "$tmp/x.html" ] && fail "a failed girdle view left $tmp/x.html"
if "$girdle" view "$tmp/r" --model quental2012 --out "$tmp/y.html" 2>"$tmp/model.err"; then
  fail "girdle view RESULT --model succeeded"
fi
grep -q "result folder" "$tmp/model.err" || fail "no 'result folder' in: $(cat "$tmp/model.err")"
browser=$(command -v chromium || command -v chromium-browser || true)
if [ -z "$browser" ]; then
  echo "SKIP: chromium is not installed (apt-get install -y chromium; scripts/setup-debian.sh lists it)"
  exit 77
fi
chrome() {
  # WebGL through SwiftShader (software), opted in so that chromium does not log its deprecation notice.
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --no-first-run \
    --user-data-dir="$tmp/profile" "$@"
}
if ! chrome --dump-dom about:blank >"$tmp/blank.html" 2>"$tmp/blank.err" || ! grep -qi "<html" "$tmp/blank.html"; then
  echo "SKIP: chromium is installed but cannot run headless here:"
  tail -5 "$tmp/blank.err"
  exit 77
fi

html="$tmp/r/report.html"
[ -s "$html" ] || { echo "FAIL: solve did not write report.html"; exit 1; }

# Self-contained: nothing fetched from the network; the only scripts are the view's data and
# its inline program.
external=$(grep -o 'https\?://[^"]*' "$html" | grep -v '^http://www.w3.org/2000/svg$' | sort -u)
[ -z "$external" ] || fail "external references: $external"
grep -qiE "<script[^>]* src=|<link[^>]* href=|<img[^>]* src=" "$html" && fail "the report loads a file"
scripts=$(grep -o "<script[^>]*>" "$html" | sort | uniq -c | tr -s ' ')
[ "$scripts" = "$(printf ' 1 <script type="application/json" id="girdle-view-data">\n 1 <script>')" ] ||
  fail "the report's scripts are not the view's two: $scripts"

chrome --dump-dom "file://$html" >"$tmp/dom.html" 2>"$tmp/dom.err" || fail "chromium --dump-dom exited non-zero"
in_file=$(grep -o "<svg" "$html" | wc -l)
in_dom=$(grep -o "<svg" "$tmp/dom.html" | wc -l)
[ "$in_file" -ge 10 ] || fail "only $in_file <svg> in the report"
[ "$in_dom" -eq "$in_file" ] || fail "$in_dom <svg> in the rendered DOM, $in_file in the file"
grep -q 'id="glenoid"' "$tmp/dom.html" || fail "the rendered DOM lacks the glenoid section"

# Console messages go to stderr as "CONSOLE(...)" lines; the page itself logs none. Chromium's
# software GL notes its own read-back of the WebGL canvas for the screenshot ("GPU stall due to
# ReadPixels", a performance note of the driver, not of the page): that line alone is allowed.
png=${shot:-$tmp/shot.png}
chrome --enable-logging=stderr --v=0 --screenshot="$png" --window-size=1400,4000 "file://$html" >"$tmp/shot.out" 2>"$tmp/shot.err" ||
  fail "chromium --screenshot exited non-zero"
if grep -E "CONSOLE|Uncaught|SyntaxError|ReferenceError|TypeError" "$tmp/shot.err" "$tmp/dom.err" |
  grep -v "GPU stall due to ReadPixels"; then
  fail "the page logged console or JavaScript messages (above)"
fi
[ -s "$png" ] && [ "$(head -c 4 "$png" | tail -c 3)" = "PNG" ] || fail "no PNG screenshot at $png"

# ---- the 3-D view: the page's self-test in chromium ----
# selftest PAGE NAME: loads PAGE#selftest and checks what the page wrote to data-selftest.
selftest() {
  chrome --enable-logging=stderr --v=0 --dump-dom "file://$1#selftest" >"$tmp/$2.dom" 2>"$tmp/$2.err" ||
    fail "$2: chromium --dump-dom exited non-zero"
  local result
  result=$(grep -o 'data-selftest="[^"]*"' "$tmp/$2.dom" | sed 's/&quot;/"/g; s/^data-selftest="//; s/"$//')
  if [ -z "$result" ]; then
    fail "$2: the view wrote no self-test result (script error?)"
  else
    echo "$2 view self-test: $result"
    local rendered changed frame pixels
    rendered=$(echo "$result" | sed 's/.*"rendered":\([0-9]*\).*/\1/')
    changed=$(echo "$result" | sed 's/.*"changed":\([0-9]*\).*/\1/')
    frame=$(echo "$result" | sed 's/.*"frame":\([0-9]*\).*/\1/')
    pixels=$(echo "$result" | sed 's/.*"pixels":\([0-9]*\).*/\1/')
    played=$(echo "$result" | sed 's/.*"played":\([0-9-]*\).*/\1/')
    [ "$played" -gt 0 ] 2>/dev/null || fail "$2: Play did not advance the frame (played $played)"
    echo "$result" | grep -qE '"hover":"[A-Za-z]' || fail "$2: the pointer over a muscle named none"
    # Drawn: over 1 % of the canvas differs from the background; the slider: over 0.2 % of it
    # changed between frame 0 and the middle frame, which the page then shows.
    [ "$rendered" -gt $((pixels / 100)) ] || fail "$2: only $rendered of $pixels pixels drawn"
    [ "$changed" -gt $((pixels / 500)) ] || fail "$2: moving the slider changed only $changed pixels"
    [ "$frame" -eq $((($3 - 1) / 2)) ] || fail "$2: the slider's middle frame is $frame, not $((($3 - 1) / 2))"
  fi
  # The only console lines allowed: the self-test's result and the driver's notes on the
  # self-test's own readPixels.
  if grep -E "CONSOLE|Uncaught|SyntaxError|ReferenceError|TypeError" "$tmp/$2.err" |
    grep -v "girdle-view-selftest" | grep -v "GPU stall due to ReadPixels"; then
    fail "$2: the view logged console or JavaScript messages (above)"
  fi
}
frames=$(sed -n 's/.*; \([0-9]*\) frames, t = .*/\1/p' "$html" | head -1)
selftest "$html" report "$frames"
selftest "$tmp/view-result.html" view-result "$frames"
selftest "$tmp/view-motion.html" view-motion "$frames"
selftest "$tmp/view-tables.html" view-tables "$frames"
# Screenshots of the view at the start, middle and end of the motion, for a look.
if [ -n "$view_shots" ]; then
  mkdir -p "$view_shots"
  for f in "start 0" "middle $((($frames - 1) / 2))" "end $(($frames - 1))"; do
    set -- $f
    chrome --hide-scrollbars --window-size=1200,900 --screenshot="$view_shots/view-$1.png" \
      "file://$html#frame=$2" >/dev/null 2>&1 || fail "screenshot of frame $2"
  done
  cmp -s "$view_shots/view-start.png" "$view_shots/view-end.png" && fail "the start and end screenshots are the same"
fi

[ "$failures" -eq 0 ] && echo "browser test passed ($in_dom svg rendered; screenshot $png)" || { echo "$failures browser check(s) failed"; exit 1; }
