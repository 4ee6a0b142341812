#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Include cycles between the modules of core/ (issue 24).

A module is a header and its source (core/pipeline/engine_feeder.h + .cpp); module A depends on B
when A's header or source includes B's header. Prints every cycle (a strongly connected component
of more than one module) and the folder-level arrows, and exits 1 when there is a cycle.

  tools/include_cycles.py [core]          # from the top of the tree
"""
import os
import re
import sys

INC = re.compile(r'^\s*#\s*include\s+"([^"]+)"', re.M)


def modules(root):
    mods = {}
    for d, _, files in os.walk(root):
        for f in files:
            if f.endswith(('.h', '.cpp')):
                rel = os.path.relpath(os.path.join(d, f), root)
                mods.setdefault(os.path.splitext(rel)[0], []).append(os.path.join(d, f))
    return mods


def graph(root):
    mods = modules(root)
    g = {m: set() for m in mods}
    for m, files in mods.items():
        for path in files:
            for inc in INC.findall(open(path, encoding='utf-8').read()):
                dep = os.path.splitext(inc)[0]
                if dep in mods and dep != m:
                    g[m].add(dep)
    return g


def sccs(g):
    index, low, stack, on, out, n = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = n[0]
        n[0] += 1
        stack.append(v)
        on.add(v)
        for w in sorted(g[v]):
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            out.append(sorted(comp))

    sys.setrecursionlimit(10000)
    for v in sorted(g):
        if v not in index:
            visit(v)
    return out


def main():
    root = sys.argv[1] if len(sys.argv) > 1 else 'core'
    g = graph(root)
    cycles = [c for c in sccs(g) if len(c) > 1]
    folders = {}
    for a, deps in g.items():
        fa = os.path.dirname(a) or '.'
        for b in deps:
            fb = os.path.dirname(b) or '.'
            if fa != fb:
                folders.setdefault(fa, set()).add(fb)
    print('folder arrows (core/ as "."):')
    for f in sorted(folders):
        print(f'  {f} -> {", ".join(sorted(folders[f]))}')
    if cycles:
        print(f'{len(cycles)} include cycle(s):')
        for c in cycles:
            print('  ' + ' <-> '.join(c))
        return 1
    print(f'no include cycle among {len(g)} modules')
    return 0


if __name__ == '__main__':
    sys.exit(main())
