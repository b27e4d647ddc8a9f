# examples/what_if_supraspinatus.py runs and prints the two solves and the change.
import os
import re
import subprocess
import sys


def test_what_if_supraspinatus(source_dir):
    run = subprocess.run([sys.executable, str(source_dir / "examples" / "what_if_supraspinatus.py")],
                         capture_output=True, text=True, env=os.environ, timeout=1200)
    assert run.returncode == 0, run.stderr
    lines = run.stdout.splitlines()
    assert lines[0].startswith("intact   optimal") and lines[1].startswith("no SUPR  optimal"), run.stdout
    change = re.match(r"change   peak DLTa ([-+][0-9.]+) N, peak GH reaction ([-+][0-9.]+) % BW", lines[2])
    assert change, run.stdout
    # Mid-range the deltoid takes over part of the supraspinatus's work.
    increase = re.match(r"largest  DLTa increase \+([0-9.]+) N at t = ([0-9.]+) s", lines[3])
    assert increase and float(increase.group(1)) > 10.0, run.stdout
