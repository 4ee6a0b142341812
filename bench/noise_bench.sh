#!/bin/bash
# IMU noise benchmark (issue 25, label bench): a simulated 8 h, 200 Hz static log (5.76 M samples,
# six channels, bench/noise_log.cpp --imu mems) read and analysed by `starcal-cli noise` on one core
# (taskset) within 10 s and 300 MB of resident memory (/usr/bin/time -v), and every axis's white
# noise within 10 % and bias instability and rate random walk within 25 % of what was simulated.
# The log (about 690 MB) is kept in STARCAL_NOISE_BENCH_DIR (default BINARY_DIR/bench/noise-data)
# and written only when missing. Prints the table and the measured numbers; exit 1 on a miss.
# usage: noise_bench.sh BINARY_DIR
set -eu
B="$1"
D="${STARCAL_NOISE_BENCH_DIR:-$B/bench/noise-data}"
mkdir -p "$D"
LOG="$D/imu-8h-200hz.txt"
if [ ! -f "$LOG" ] || [ ! -f "$LOG.truth.json" ]; then
  "$B/bench/noise_log" "$LOG" --hours 8 --rate 200 --seed 1 --imu mems
fi
PIN=""
command -v taskset > /dev/null && PIN="taskset -c 0"
cat "$LOG" > /dev/null  # from the page cache, as a second read would be
/usr/bin/time -v $PIN "$B/app/starcal-cli" noise "$LOG" --json "$D/noise.json" --csv "$D/noise.csv" --quiet \
  > "$D/table.txt" 2> "$D/time.txt"
cat "$D/table.txt"
python3 - "$D/noise.json" "$LOG.truth.json" "$D/time.txt" <<'PY'
import json, re, sys
r = json.load(open(sys.argv[1])); t = json.load(open(sys.argv[2])); tv = open(sys.argv[3]).read()
wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", tv).group(1)
parts = [float(x) for x in wall.split(":")]
wall_s = parts[-1] + 60 * parts[-2] + (3600 * parts[-3] if len(parts) > 2 else 0)
user = float(re.search(r"User time \(seconds\): (\S+)", tv).group(1))
sys_s = float(re.search(r"System time \(seconds\): (\S+)", tv).group(1))
rss_mb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", tv).group(1)) / 1024.0
ok = True
print(f"samples {r['samples']}, period {r['period_s'] * 1e3:.3f} ms, {r['duration_s'] / 3600:.2f} h, "
      f"taus to {r['max_tau_s']:.0f} s")
print(f"time: wall {wall_s:.2f} s (user {user:.2f} s, sys {sys_s:.2f} s), max RSS {rss_mb:.1f} MB "
      f"(targets 10 s, 300 MB)")
ok &= wall_s <= 10.0 and rss_mb <= 300.0
want = [("white", "white", ("gyro_deg_sqrt_h", "accel_ug_sqrt_hz"), 0.10),
        ("bias_instability", "bias_instability", ("gyro_deg_h", "accel_ug"), 0.25),
        ("rate_random_walk", "rate_random_walk", ("gyro_deg_h_sqrt_h", "accel_ug_sqrt_h"), 0.25)]
for key, tkey, (gk, ak), tol in want:
    for c, name in enumerate(["gyro_x", "gyro_y", "gyro_z", "accel_x", "accel_y", "accel_z"]):
        truth = t[tkey][gk if c < 3 else ak][c % 3]
        term = r["channels"][name]["terms"][key]
        if not term["seen"]:
            print(f"  {name:8s} {key:17s} NOT SEEN ({term['why']}); simulated {truth:.4g} {term['unit']}")
            ok = False
            continue
        err = term["value"] / truth - 1
        good = abs(err) <= tol
        ok &= good
        print(f"  {name:8s} {key:17s} {term['value']:10.4g} +- {term['sigma']:.2g} {term['unit']:14s} simulated "
              f"{truth:8.4g}: {100 * err:+6.2f} % (limit {100 * tol:.0f} %) {'ok' if good else 'MISSED'}")
for w in r["warnings"]:
    print(f"  warning {w['code']}: {w['message']}")
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
