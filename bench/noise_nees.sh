#!/bin/bash
# The verdict's noise check and the fitted scenario (issue 25, label bench):
#  1. a static log of paper-group1's IMU (bench/noise_log.cpp --imu paper: ARW 0.005 deg/sqrt(h),
#     VRW 10 ug/sqrt(Hz); 2 h at 100 Hz) gives the fitted figures (`starcal-cli noise
#     --write-scenario`);
#  2. paper-group1's calibration with a scenario that states 3x the true ARW and one that states a
#     third of it (filter.q.arw_deg_sqrt_h; the simulated IMU stays paper-group1's): the verdict
#     names ARW and the value the data suggest, within 10 % of the simulated one;
#  3. the same calibration data with the fitted figures as the filter's Q: 100 Monte Carlo runs,
#     every state's NEES within 0.6 to 1.4 (the 3x and 1/3 scenarios' NEES printed beside it).
# usage: noise_nees.sh BINARY_DIR
set -eu
B="$1"
CLI="$B/app/starcal-cli"
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT
"$B/bench/noise_log" "$D/static.txt" --hours 2 --rate 100 --seed 7 --imu paper
"$CLI" noise "$D/static.txt" --json "$D/noise.json" --write-scenario "$D/fitted.json" --preset paper-group1 --quiet \
  > "$D/noise.txt"
grep -E "^(gyro|accel)_. +white" "$D/noise.txt"
"$CLI" scenario --preset paper-group1 > "$D/base.json"
python3 - "$D" <<'PY'
import json, sys
d = sys.argv[1]
base = json.load(open(f"{d}/base.json")); fit = json.load(open(f"{d}/fitted.json"))
def write(name, arw=None, vrw=None):
    s = json.loads(json.dumps(base)); s["name"] = name
    q = s.setdefault("filter", {}).setdefault("q", {})
    if arw is not None: q["arw_deg_sqrt_h"] = arw
    if vrw is not None: q["vrw_ug_sqrt_hz"] = vrw
    json.dump(s, open(f"{d}/{name}.json", "w"), indent=1)
arw = base["imu"]["arw_deg_sqrt_h"]; arw = arw if isinstance(arw, list) else [arw] * 3
write("arw3x", arw=[3 * a for a in arw])
write("arw1_3", arw=[a / 3 for a in arw])
write("fitted", arw=fit["imu"]["arw_deg_sqrt_h"], vrw=fit["imu"]["vrw_ug_sqrt_hz"])
print("fitted filter.q: arw_deg_sqrt_h", fit["imu"]["arw_deg_sqrt_h"], "vrw_ug_sqrt_hz", fit["imu"]["vrw_ug_sqrt_hz"])
PY
for s in arw3x arw1_3; do
  "$CLI" run --scenario "$D/$s.json" --json "$D/run-$s.json" --quiet > /dev/null || true
done
for s in fitted arw3x arw1_3; do
  "$CLI" montecarlo --scenario "$D/$s.json" --runs 100 --json "$D/mc-$s.json" --quiet > /dev/null
done
python3 - "$D" <<'PY'
import json, sys
d = sys.argv[1]
ok = True
for s, code in (("arw3x", "noise_overstated"), ("arw1_3", "noise_understated")):
    v = json.load(open(f"{d}/run-{s}.json"))["verdict"]
    rs = [r for r in v["reasons"] if r["code"] == code and r["message"].startswith("ARW")]
    if not rs:
        print(f"{s}: verdict {v['status']}, no {code} reason for ARW: MISSED"); ok = False; continue
    m = rs[0]["message"]
    data = [float(x) for x in m.split("the data show ")[1].split(" deg/sqrt(h)")[0].split(", ")]
    good = all(abs(x / 0.005 - 1) < 0.10 for x in data)
    ok &= good
    print(f"{s}: verdict {v['status']}, {code}: {m}")
    print(f"   the data suggest {data} deg/sqrt(h), simulated 0.005: {'ok' if good else 'MISSED'}")
names = None
rows = {}
for s in ("fitted", "arw3x", "arw1_3"):
    st = json.load(open(f"{d}/mc-{s}.json"))["states"]
    names = list(st.keys())
    rows[s] = [st[n]["nees"] for n in names]
print("NEES over 100 runs (mean of (error/sigma)^2 per state):")
print("state     " + "".join(f"{n:>9s}" for n in names))
for s in ("fitted", "arw3x", "arw1_3"):
    print(f"{s:9s} " + "".join(f"{x:9.3f}" for x in rows[s]))
bad = [n for n, x in zip(names, rows["fitted"]) if not (0.6 <= x <= 1.4)]
print("fitted scenario: every state's NEES in [0.6, 1.4]" if not bad else f"fitted scenario: NEES outside [0.6, 1.4]: {bad}")
ok &= not bad
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
