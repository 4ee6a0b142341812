#!/bin/bash
# Live-link benchmark (label bench): 2,000 IMU frames/s (one sample per frame) and 10 star
# frames/s over UDP loopback in real time for 30 s; passes when no frame is lost and 99.9 % of
# datagrams are through the filter within 5 ms of their arrival (the maximum is printed too).
# usage: live_bench.sh BINARY_DIR
set -eu
B="$1/app"
D=$(mktemp -d)
trap 'rm -rf "$D"' EXIT
LIVE="$B/starcal-cli"
"$LIVE" replay 2>&1 | grep -q "unknown command" && LIVE="$B/starcal-live"
"$B/starcal-cli" scenario --preset paper-group1 > "$D/base.json"
python3 - "$D/base.json" "$D/sc.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
j["name"] = "bench-2000hz"
j["imu"]["rate_hz"] = 2000.0
j["star_sensor"]["rate_hz"] = 10.0
# Three stars a frame: the receiver aligns from the data (two well-separated stars) at once; with
# paper-group1's one star per 15 s it would need one star for 20 s and never align in 30 s.
j["star_sensor"]["stars_per_frame"] = 3
j["plan"]["segments"] = [{"type": "hold", "until_s": 10.0},
                         {"type": "rotate", "axis": "z", "rate_deg_s": 15.0, "duration_s": 6.0, "label": "heading +90 deg"},
                         {"type": "hold", "until_s": 30.0}]
json.dump(j, open(sys.argv[2], "w"))
PY
"$LIVE" live --listen udp://127.0.0.1:0 --scenario "$D/sc.json" --idle 1.5 --json "$D/live.json" --quiet 2> "$D/live.err" &
PID=$!
for i in $(seq 100); do grep -q "listening on" "$D/live.err" 2>/dev/null && break; sleep 0.1; done
PORT=$(sed -n 's/.*udp:\/\/127.0.0.1:\([0-9]*\).*/\1/p' "$D/live.err" | head -1)
"$B/starcal-simdevice" --scenario "$D/sc.json" --to "udp://127.0.0.1:$PORT" --speed 1 --batch 1 > "$D/dev.json"
rc=0
wait $PID || rc=$?  # the verdict of a 30 s plan is not this benchmark's point (printed below)
python3 - "$D/live.json" "$D/dev.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); d = json.loads(open(sys.argv[2]).read().strip().splitlines()[-1])
L = s["link"]; imu = [x for x in L["streams"] if x["type"] == "imu"][0]
stars = [x for x in L["streams"] if x["type"] == "stars"][0]
lat = s["chunk_latency_ms"]
print(f"sent {d['injected']['sent']} frames in {d['wall_s']:.2f} s: IMU {imu['frames']} frames "
      f"({imu['frames'] / d['simulated_s']:.0f}/s), stars {stars['frames']} ({stars['frames'] / d['simulated_s']:.1f}/s)")
print(f"lost {L['totals']['lost']}, crc failures {L['decoder']['crc_failures']}, "
      f"arrival-to-filter latency p50 {lat['p50']:.2f} ms, p99 {lat['p99']:.2f} ms, p99.9 {lat['p999']:.2f} ms, "
      f"max {lat['max']:.2f} ms over {lat['chunks']} datagrams")
used = s["counters"]["imu_samples"]
print(f"the filter took {used} IMU samples and {s['counters']['stars_used']} stars; verdict {s['verdict']['status']}")
ok = (L["totals"]["lost"] == 0 and L["decoder"]["crc_failures"] == 0 and lat["p999"] < 5.0 and imu["frames"] >= 59990
      and used >= 0.95 * imu["frames"])  # the alignment's static start is not fed to the filter
print("PASS" if ok else "FAIL")
sys.exit(0 if ok else 1)
PY
