#!/usr/bin/env python3
"""Runs every file of the hostile-input corpus (tests/data/hostile/manifest.tsv) through its
girdle command and checks what issue 18 asks of each:
  - no crash: an exit code girdle defines (0 ok, 1 error, 2 input error, 3 solved with failed
    frames), never a signal or an uncaught exception;
  - bounded: within TIME_LIMIT_S and MEMORY_LIMIT_GB;
  - a clear error: when girdle refuses, its "girdle:" line names the file, and no line is
    longer than LINE_LIMIT characters;
  - nothing left behind: a refused input leaves no output in the command's scratch folder;
  - no silent acceptance: a damaged file girdle accepts (exit 0) must have been noted in its
    output (an issue, warning or note naming what was wrong), unless the damage is harmless by
    design (BENIGN: line endings, a byte-order mark, a missing final newline, a blank line, a
    subnormal number; the 2000-body chain is a valid model that must check in seconds).
Also runs a few inputs made here because they are too large to store (a 10 MB line, a YAML
anchor bomb that expands when read, a 2000-body chain). Prints one line per failure and a
summary; exit 1 if any check fails.

Usage: python3 tests/hostile/run_corpus.py GIRDLE ROOT
"""
import os
import pathlib
import resource
import shutil
import subprocess
import sys
import tempfile
import time

# Under AddressSanitizer (scripts/sanitize.sh sets ASAN_OPTIONS) girdle runs several times
# slower, and ASan reserves terabytes of address space for its shadow memory, so the memory
# limit (an address-space limit) is left to ASan's own checks there.
SANITIZED = "ASAN_OPTIONS" in os.environ
TIME_LIMIT_S = 150 if SANITIZED else 30
MEMORY_LIMIT_GB = 4
LINE_LIMIT = 600
BENIGN = ("crlf", "bom", "no_final_newline", "row_blank", "n3_tiny", "n40_tiny", "valid", "chain2000")
# Damage that leaves a valid file of the kind: a cut right after a digit of the last value is a
# shorter table whose last value is that digit; girdle cannot tell, so accepting it is right.
STILL_VALID = ("emg/truncated_66pct.csv", "emg/truncated_95pct.csv")
NOTED = ("issue", "warning", "note", "missing", "ignored", "skipped", "interpolated", "extrapolated", "bridged",
         "not ok", "unassembled", "left out", "repeated", "duplicate", "filled", "held")


def limit_memory():
    if SANITIZED:
        return
    size = MEMORY_LIMIT_GB << 30
    resource.setrlimit(resource.RLIMIT_AS, (size, size))


def run(girdle, root, command, rel, result, tmp):
    args = [a.format(file=str(root / "tests/data/hostile" / rel) if not rel.startswith("/") else rel, tmp=tmp,
                     result=result) for a in command.split()]
    args = [str(root / a) if a.startswith("tests/data/opensim-arm26") else a for a in args]
    t0 = time.monotonic()
    try:
        p = subprocess.run([girdle, *args], capture_output=True, text=True, errors="replace", timeout=TIME_LIMIT_S,
                           preexec_fn=limit_memory, cwd=tmp)
    except subprocess.TimeoutExpired:
        return None, "", "", time.monotonic() - t0
    return p.returncode, p.stdout, p.stderr, time.monotonic() - t0


def check(rel, code, out, err, seconds, tmp):
    name = pathlib.Path(rel).name
    stem = pathlib.Path(rel).stem
    if code is None:
        return f"hang: over {TIME_LIMIT_S} s"
    if code < 0 or code not in (0, 1, 2, 3):
        return f"crash: exit {code}: {err.strip()[-300:]}"
    if "terminate called" in err or "Segmentation" in err:
        return f"crash: {err.strip()[-300:]}"
    long_line = max((len(l) for l in (out + err).splitlines()), default=0)
    if long_line > LINE_LIMIT:
        return f"a line of {long_line} characters"
    if code in (1, 2):
        first = next((l for l in err.splitlines() if l.startswith("girdle:")), "")
        if not first:
            return f"refused without a 'girdle:' line: {err.strip()[:200]!r}"
        if name not in first and stem not in first:
            return f"error does not name the file: {first[:300]!r}"
        left = [p for p in pathlib.Path(tmp).rglob("*")]
        if left:
            return f"refused, but left {len(left)} paths behind (e.g. {left[0].relative_to(tmp)})"
    if code == 0 and not any(stem == b or stem.endswith(b) for b in BENIGN) and rel not in STILL_VALID:
        text = (out + err).lower()
        if not any(w in text for w in NOTED):
            return "damaged file accepted with exit 0 and nothing noted"
    return None


def generated(tmp_root):
    """Inputs too large to store: (relative name, command, path)."""
    d = pathlib.Path(tmp_root)
    made = []
    long_line = d / "long_line.yaml"
    long_line.write_text("format_version: 1\nname: " + "x" * (10 << 20) + "\nbodies: []\n")
    made.append(("long_line.yaml", "model check {file}", long_line))
    bomb = d / "anchor_bomb.yaml"
    lines = ["l0: &l0 [" + ", ".join(["lol"] * 10) + "]"]
    lines += [f"l{i}: &l{i} [" + ", ".join([f"*l{i - 1}"] * 10) + "]" for i in range(1, 12)]
    bomb.write_text("\n".join(lines) + "\nformat_version: 1\nname: bomb\nbodies: []\n")
    made.append(("anchor_bomb.yaml", "model check {file}", bomb))
    chain = d / "chain2000.yaml"
    text = ["format_version: 1", "name: chain", "bodies:"]
    for i in range(2000):
        text += [f"  - name: B{i}", "    mass_kg: 1", "    inertia: {principal: [0.01, 0.01, 0.01]}",
                 f"    position_m: [0, {-0.1 * i - 0.05:.2f}, 0]", "    axes: {x: [1, 0, 0], y: [0, 1, 0], z: [0, 0, 1]}",
                 "    landmarks: {top: [0, 0.05, 0], bottom: [0, -0.05, 0]}"]
    text.append("joints:")
    for i in range(2000):
        parent = "ground" if i == 0 else f"B{i - 1}"
        ppoint = "[0, 0, 0]" if i == 0 else "bottom"
        text += [f"  - name: J{i}", "    type: spherical", f"    parent: {parent}", f"    parent_point: {ppoint}",
                 f"    child: B{i}", "    child_point: top"]
    chain.write_text("\n".join(text) + "\n")
    made.append(("chain2000.yaml", "model check {file}", chain))
    csv = d / "long_csv_line.csv"
    csv.write_text("time," + ",".join(f"c{i}" for i in range(200000)) + "\n0," + ",".join("1" for _ in range(200000)) + "\n")
    made.append(("long_csv_line.csv", "emg onoff {file} --out {tmp}/emg", csv))
    return made


def main():
    girdle, root = sys.argv[1], pathlib.Path(sys.argv[2]).resolve()
    rows = [l.split("\t") for l in (root / "tests/data/hostile/manifest.tsv").read_text().splitlines()[1:] if l]
    failures, codes, slowest = [], {}, (0.0, "")
    with tempfile.TemporaryDirectory() as work:
        result = pathlib.Path(work) / "result"
        made = subprocess.run([girdle, "solve", "--out", str(result)], capture_output=True, text=True)
        if made.returncode != 0:
            sys.exit(f"could not make the result folder the load comparisons need: {made.stderr}")
        cases = [(rel, command, None) for rel, command in rows]
        cases += [(name, command, path) for name, command, path in generated(work)]
        for rel, command, path in cases:
            tmp = tempfile.mkdtemp(dir=work)
            code, out, err, seconds = run(girdle, root, command, str(path) if path else rel, str(result), tmp)
            codes[code] = codes.get(code, 0) + 1
            slowest = max(slowest, (seconds, rel))
            problem = check(str(path) if path else rel, code, out, err, seconds, tmp)
            if rel.split("/")[-1].startswith("valid.") and code not in (0, 3):
                problem = f"the valid seed is refused: {err.strip()[:300]}"
            if problem:
                failures.append(f"{rel}: {problem}")
            shutil.rmtree(tmp, ignore_errors=True)
    for f in failures:
        print("FAIL", f)
    print(f"{len(cases)} hostile inputs ({len(rows)} stored, {len(cases) - len(rows)} made here); exit codes "
          + ", ".join(f"{k}: {v}" for k, v in sorted(codes.items(), key=lambda kv: str(kv[0])))
          + f"; slowest {slowest[1]} {slowest[0]:.1f} s; {len(failures)} failed")
    sys.exit(1 if failures else 0)


if __name__ == "__main__":
    main()
