#!/usr/bin/env python3
# The designed-plans table of docs/results.md (issue 14): `starcal-cli design` for each field and
# table kind to the paper plan's own alpha sigma, then a 100-run Monte Carlo of each designed plan
# (truth drawn from the prior, seed 1), printed as a Markdown table (target / predicted / MC std).
# usage: design_mc.py BINARY_DIR [--margin F] [--runs N] [--only PRESET:TABLE]
# Takes minutes (the search and 100 runs per cell); not part of any test.
import argparse
import json
import os
import subprocess
import sys
import tempfile

CELLS = [
    ("paper-group1", "two-axis", "alpha=0.6637,0.1874,1.248", "10 deg (group 1)"),
    ("paper-group1", "three-axis", "alpha=0.6637,0.1874,1.248", "10 deg (group 1)"),
    ("paper-group1", "manual", "alpha=0.6637,0.1874,1.248", "10 deg (group 1)"),
    ("paper-group2", "two-axis", "alpha=0.6751,0.189,8.588", "1 deg (group 2)"),
    ("paper-group2", "three-axis", "alpha=0.6751,0.189,8.588", "1 deg (group 2)"),
    ("paper-group2", "manual", "alpha=0.6751,0.189,8.588", "1 deg (group 2)"),
    ("sky-wide", "two-axis", "alpha=1,1,3", "10 deg, real sky (sky-wide)"),
]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("bindir")
    ap.add_argument("--margin", type=float, default=None)
    ap.add_argument("--runs", type=int, default=100)
    ap.add_argument("--only", default=None)
    a = ap.parse_args()
    cli = os.path.join(a.bindir, "app", "starcal-cli")
    d = tempfile.mkdtemp()
    misses = 0
    cells = 0
    for preset, table, target, field in CELLS:
        if a.only and a.only != preset + ":" + table:
            continue
        dj, pj, sj, mj = (os.path.join(d, n) for n in ("d.json", "plan.json", "sc.json", "mc.json"))
        cmd = [cli, "design", "--preset", preset, "--target", target, "--table", table, "--json", dj, "--quiet"]
        if a.margin is not None:
            cmd += ["--margin", str(a.margin)]
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL).returncode
        r = json.load(open(dj))
        if rc not in (0, 6):
            sys.exit("design failed: %s" % " ".join(cmd))
        json.dump(r["plan"], open(pj, "w"))
        json.dump({"preset": preset, "truth_mode": "drawn"}, open(sj, "w"))
        subprocess.run([cli, "montecarlo", "--scenario", sj, "--plan", pj, "--runs", str(a.runs), "--seed", "1",
                        "--json", mj, "--quiet"], stdout=subprocess.DEVNULL, check=True)
        mc = json.load(open(mj))
        turns = sum(1 for s in r["plan"]["segments"] if s.get("type") != "hold")
        cellsText = []
        for ax in ("alpha_x", "alpha_y", "alpha_z"):
            t = r["target"].get(ax)
            p = r["predicted_sigma"][ax]
            s = mc["states"][ax]["std"]
            cells += 1
            miss = t is not None and s > t
            misses += miss
            txt = "%.4g / %.4g / %.4g (%+.0f %%)" % (t if t is not None else float("nan"), p, s, 100 * (s / p - 1))
            cellsText.append("**" + txt + "**" if miss else txt)
        print("| %s | %s | %.0f s, %d turns | %.0f %% shorter | %d, %.1f s | %s | %s | %s |%s" % (
            field, table, r["duration_s"], turns, 100 * (1 - r["duration_s"] / 1000.0), r["evaluations"],
            r["search_s"] if "search_s" in r else float("nan"), *cellsText, "" if r["reached"] else " (not reached)"),
            flush=True)
    print("cells above the target: %d of %d" % (misses, cells))


if __name__ == "__main__":
    main()
