#!/usr/bin/env python3
"""compare-result-folders.py OLD NEW: whether two trees of result folders (scripts/result-snapshot.sh)
hold the same files byte for byte, timing fields and the folders' own paths aside. Exit 1 and
the first difference of each file otherwise."""
import os
import re
import sys

TIMING = re.compile(r'"(solve_seconds|total_seconds|seconds|wall_seconds|cpu_seconds)": [-0-9.e+]+'
                    r'|<th>solve time \(s\)</th><td class="num">[-0-9.e+]+</td>')


def files(root):
    return sorted(os.path.relpath(os.path.join(d, f), root) for d, _, names in os.walk(root) for f in names)


def normalised(path, root):
    with open(path, errors="replace") as f:
        return TIMING.sub("T", f.read().replace(os.path.abspath(root), "<OUT>"))


def main(old, new):
    same = True
    a, b = files(old), files(new)
    if a != b:
        print("file lists differ:", sorted(set(a) ^ set(b)))
        same = False
    for name in sorted(set(a) & set(b)):
        x, y = normalised(os.path.join(old, name), old), normalised(os.path.join(new, name), new)
        if x != y:
            i = next((i for i in range(min(len(x), len(y))) if x[i] != y[i]), min(len(x), len(y)))
            print(f"{name} differs at character {i}:\n  old ...{x[max(0, i - 80):i + 80]!r}\n  new ...{y[max(0, i - 80):i + 80]!r}")
            same = False
    print(("identical" if same else "DIFFERENT") + f" ({len(a)} files)")
    return 0 if same else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1], sys.argv[2]))
