#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""An imperfect rig calibrates (issue "Calibrate real hardware", done-when 1).

starcal-simdevice plays a rig that shares nothing with the receiver but the scenario file: its
own seed, a table 4/-3/137 deg off the scenario's attitude, every turn up to 3 deg and 2 s off,
star lists 300 ms late, an IMU clock 20 ppm fast, 2 % of the frames dropped and 2 % duplicated
(and one case with lists 420 ms late and the IMU clock 35 ppm slow).
`starcal-cli live` receives it over UDP with no seed. For the paper-group1 and sky-wide
geometries, with synthetic and with catalogue stars, it checks that
  - every alpha, eps and nabla is within 3 sigma of the device's truth,
  - each sigma is within 10 % of a simulation of the same true motion with the paper's given
    alignment (the device's report carries that motion as a scenario),
  - at least 95 % of the identified stars are used, and the verdict is PASS.
usage: imperfect_rig.py BINARY_DIR [--table FILE.md]
"""
import json
import os
import subprocess
import sys
import tempfile
import time

B = os.path.join(sys.argv[1], "app")
TABLE = sys.argv[sys.argv.index("--table") + 1] if "--table" in sys.argv else None
RIG = ["--attitude-offset", "4,-3,137", "--plan-jitter", "3,2", "--star-latency", "300", "--imu-clock-ppm", "20",
       "--seed", "9", "--drop", "0.02", "--duplicate", "0.02"]
# name, scenario, rig options (None: RIG)
CASES = [
    ("paper-group1, synthetic stars", {"preset": "paper-group1"}),
    ("paper-group1, catalogue stars", {"preset": "paper-group1", "star_sensor": {"mode": "catalog", "catalog": "bundled",
                                                                                  "stars_per_frame": 3}}),
    ("sky-wide, catalogue stars", {"preset": "sky-wide"}),
    ("sky-wide, synthetic stars", {"preset": "sky-wide", "star_sensor": {"mode": "synthetic", "stars_per_frame": 3}}),
    # The two sessions the issue opened with (15 stars used, alpha_y 2814" off; 1 star of 2264).
    ("issue case 1: paper-group1, device seed 5, 2 % drops and duplicates", {"preset": "paper-group1"},
     ["--seed", "5", "--drop", "0.02", "--duplicate", "0.02"]),
    ("issue case 2: sky-wide, table heading 20 deg off", {"preset": "sky-wide"}, ["--attitude-offset", "0,0,20"]),
    # Star lists 420 ms late cut the IMU batches off the 100 ms grid (2 + 8 samples): the frame
    # period varies, which was taken for a clock jump a second, so the IMU clock's rate to TAI was
    # paused for half the samples and nabla_z came out 48 sigma off under a PASS.
    ("sky-wide, star lists 420 ms late, IMU clock 35 ppm slow", {"preset": "sky-wide"},
     ["--seed", "4242", "--attitude-offset", "1.5,-2,-131", "--plan-jitter", "2,1.5", "--star-latency", "420",
      "--imu-clock-ppm", "-35", "--star-time-offset", "6", "--drop", "0.01"]),
]
if os.environ.get("STARCAL_RIG"):  # experiments: other rig options, one case
    RIG = os.environ["STARCAL_RIG"].split()
    CASES = [c[:2] for c in CASES[int(os.environ.get("STARCAL_RIG_CASE", "0")):][:1]]
STATES = ["eps_x", "eps_y", "eps_z", "nabla_x", "nabla_y", "nabla_z", "alpha_x", "alpha_y", "alpha_z"]


# The uncertainty budget of live and replay (their verdicts are compared) with a small Monte Carlo
# check: this test is about the rig, and 50 runs per geometry cost minutes (tst_uncertainty_budget
# tests the budget).
BUDGET = ["--budget-runs", "5"]


def run_case(d, i, name, scenario, rig):
    sc = os.path.join(d, f"sc{i}.json")
    json.dump(scenario, open(sc, "w"))
    live_json, rep_json, sim_json = (os.path.join(d, f"{k}{i}.json") for k in ("live", "rep", "sim"))
    rec = os.path.join(d, f"s{i}.scr")
    live = subprocess.Popen([os.path.join(B, "starcal-cli"), "live", "--listen", "udp://127.0.0.1:0", "--scenario", sc,
                             "--idle", "2", "--record", rec, "--json", live_json, "--quiet"] + BUDGET,
                            stderr=subprocess.PIPE,
                            text=True)
    line = live.stderr.readline()  # "listening on udp://127.0.0.1:PORT"
    if "listening on" not in line:
        raise SystemExit(f"{name}: receiver did not start: {line}")
    port = line.strip().rsplit(":", 1)[1]
    dev = subprocess.run([os.path.join(B, "starcal-simdevice"), "--scenario", sc, "--to", f"udp://127.0.0.1:{port}",
                          "--speed", "250", "--report", rep_json] + rig, capture_output=True, text=True)
    if dev.returncode != 0:
        raise SystemExit(f"{name}: simdevice failed: {dev.stderr}")
    code = live.wait(timeout=600)
    s = json.load(open(live_json))
    rep = json.load(open(rep_json))
    # The same true motion, simulated, with the paper's given alignment.
    true_sc = os.path.join(d, f"true{i}.json")
    json.dump(rep["truth"]["scenario"], open(true_sc, "w"))
    subprocess.run([os.path.join(B, "starcal-cli"), "run", "--scenario", true_sc, "--seed", str(rep["truth"]["seed"]),
                    "--json", sim_json, "--quiet", "--no-budget"],
                   capture_output=True, check=False)
    sim = json.load(open(sim_json))
    # The replay of the recording is the live session, bit for bit.
    rep_out = os.path.join(d, f"replay{i}.json")
    subprocess.run([os.path.join(B, "starcal-cli"), "replay", rec, "--json", rep_out, "--quiet"] + BUDGET,
                   capture_output=True)
    replay = json.load(open(rep_out))
    same = all(json.dumps(replay[k], sort_keys=True) == json.dumps(s[k], sort_keys=True)
               for k in ("final", "counters", "verdict", "alignment"))
    return code, s, rep, sim, same


def main():
    failures = []
    rows = []
    with tempfile.TemporaryDirectory() as d:
        for i, case in enumerate(CASES):
            name, scenario = case[0], case[1]
            rig = case[2] if len(case) > 2 else RIG
            t0 = time.time()
            code, s, rep, sim, same = run_case(d, i, name, scenario, rig)
            if not same:
                failures.append(f"{name}: the replay of the recording differs from the live result")
            fin, sfin = s["final"], sim["final"]
            worst_z, worst_ratio = 0.0, 0.0
            for k in STATES:
                v = fin[k]
                if v["error"] is None:
                    failures.append(f"{name}: no truth for {k}")
                    continue
                z = abs(v["error"]) / v["sigma"]
                ratio = v["sigma"] / sfin[k]["sigma"] - 1.0
                worst_z = max(worst_z, z)
                worst_ratio = max(worst_ratio, abs(ratio))
                if z > 3.0:
                    failures.append(f"{name}: {k} error {v['error']:.4g} {v['unit']} is {z:.2f} sigma")
                if abs(ratio) > 0.10:
                    failures.append(f"{name}: {k} sigma {v['sigma']:.4g} vs {sfin[k]['sigma']:.4g} of the simulation "
                                    f"({100 * ratio:+.1f} %)")
            sess = s["link"]["session"]
            identified = sess["stars_received"] - sess["stars_unidentified"]
            used = s["counters"]["stars_used"]
            frac = used / identified if identified else 0.0
            if frac < 0.95:
                failures.append(f"{name}: {used} of {identified} identified stars used ({100 * frac:.1f} %)")
            status = s["verdict"]["status"]
            if status != "PASS" or code != 0:
                failures.append(f"{name}: verdict {status}, exit {code}: " +
                                "; ".join(r["code"] for r in s["verdict"]["reasons"] if r["severity"] != "info"))
            a = s["alignment"]
            errs = " ".join("%+.2f" % fin[k]["error"] for k in STATES[6:])
            sigs = " ".join("%.2f" % fin[k]["sigma"] for k in STATES[6:])
            rows.append(f"| {name} | {status} | {worst_z:.2f} | {100 * worst_ratio:.1f} % | {used}/{identified} "
                        f"({100 * frac:.1f} %) | {sess['stars_no_reference']} | {sess['star_frames_stale']} | "
                        f"{a.get('method')} at {a.get('t_s', 0):.0f} s | "
                        f"{errs} | {sigs} | {'yes' if same else 'NO'} | {time.time() - t0:.0f} s |")
    table = ("| case | verdict | worst error/sigma (eps, nabla, alpha) | worst sigma vs given-alignment simulation | "
             "stars used/identified | unknown ids | stale lists | alignment | alpha error x y z (\") | "
             "alpha sigma x y z (\") | replay bit for bit | wall |\n|---|---|---|---|---|---|---|---|---|---|---|---|\n" +
             "\n".join(rows))
    print(table)
    if TABLE:
        open(TABLE, "w").write(table + "\n")
    for f in failures:
        print("FAIL:", f)
    print(f"{len(CASES) - len({f.split(':')[0] for f in failures})} passed, "
          f"{len({f.split(':')[0] for f in failures})} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
