#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The longest functions of the tree (issue 24: none over 120 lines outside tables of data).

Usage: scripts/function_lengths.py [--top N] [--max LINES] [DIR ...]
Lists functions (and lambdas' enclosing functions) by length in lines, from Universal Ctags'
start and end lines (`ctags --fields=+ne`). With --max, exits 1 when a function not listed in
scripts/function_lengths.exempt is longer than LINES.
"""
import argparse
import os
import subprocess
import sys

ap = argparse.ArgumentParser()
ap.add_argument("--top", type=int, default=10)
ap.add_argument("--max", type=int, default=0)
ap.add_argument("dirs", nargs="*", default=["core", "app", "widgets"])
a = ap.parse_args()
root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
os.chdir(root)
out = subprocess.run(["ctags", "-R", "--sort=no", "--languages=C++", "--c++-kinds=f", "--fields=+ne", "-o", "-"] + a.dirs,
                     capture_output=True, text=True, check=True).stdout
exempt = set()
ex = os.path.join(root, "scripts", "function_lengths.exempt")
if os.path.exists(ex):
    for line in open(ex):
        line = line.split("#", 1)[0].strip()
        if line:
            exempt.add(line)
rows = []
for line in out.splitlines():
    f = line.split("\t")
    if len(f) < 4:
        continue
    name, path = f[0], f[1]
    start = end = None
    scope = ""
    for x in f[3:]:
        if x.startswith("line:"):
            start = int(x[5:])
        elif x.startswith("end:"):
            end = int(x[4:])
        elif x.startswith(("class:", "struct:")):
            scope = x.split(":", 1)[1].split("::")[-1] + "::"
    if start and end:
        rows.append((end - start + 1, path, start, scope + name))
rows.sort(key=lambda r: (-r[0], r[1], r[2]))
for n, path, start, name in rows[: a.top]:
    mark = "  (exempt: a table of data)" if f"{path}:{name}" in exempt else ""
    print(f"{n:5d}  {path}:{start}  {name}{mark}")
if a.max:
    bad = [r for r in rows if r[0] > a.max and f"{r[1]}:{r[3]}" not in exempt]
    if bad:
        print(f"{len(bad)} functions over {a.max} lines", file=sys.stderr)
        sys.exit(1)
