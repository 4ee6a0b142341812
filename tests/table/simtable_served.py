#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""starcal-simdevice --table-listen over TCP (docs/table.md): the served simulated table.

A host written here (not StarCal's driver) speaks the command language over a loopback socket
while the device sends its frames to a UDP port nobody reads. Cases, each bounded in wall time:
  - identification, interlocks, a position move that settles at its demand, the readback line;
  - the host watchdog: a host that goes silent while the table turns at 10 deg/s finds the
    interlocks faulted and the table at rest (the device's report: one watchdog trip, at rest);
  - the injected link drop: the table closes the link mid-move and stops by itself;
  - the injected refusal: a demand answered ERR -200.
usage: simtable_served.py BINARY_DIR
"""
import json
import os
import re
import socket
import subprocess
import sys
import time

SIMDEV = os.path.join(sys.argv[1], "app", "starcal-simdevice")
FAILED = []


def check(cond, what):
    print(("ok   " if cond else "FAIL ") + what)
    if not cond:
        FAILED.append(what)


def start(extra, duration=60):
    udp = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    udp.bind(("127.0.0.1", 0))
    port = udp.getsockname()[1]
    p = subprocess.Popen([SIMDEV, "--preset", "paper-group1", "--to", "udp://127.0.0.1:%d" % port, "--table-listen",
                          "tcp://127.0.0.1:0", "--duration", str(duration)] + extra,
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    t0 = time.time()
    line = ""
    while time.time() - t0 < 20:
        line = p.stderr.readline()
        m = re.search(r"table serving on tcp://127\.0\.0\.1:(\d+)", line)
        if m:
            s = socket.create_connection(("127.0.0.1", int(m.group(1))), timeout=5)
            return p, s, udp
    p.kill()
    raise SystemExit("starcal-simdevice did not serve its table: " + line)


class Host:
    def __init__(self, s):
        self.s, self.buf = s, b""

    def ask(self, line):
        self.s.sendall((line + "\n").encode())
        while b"\n" not in self.buf:
            d = self.s.recv(4096)
            if not d:
                return None
            self.buf += d
        r, self.buf = self.buf.split(b"\n", 1)
        return r.decode()


def finish(p, s, udp):
    try:
        s.close()
    except OSError:
        pass
    try:
        out, err = p.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        p.kill()
        out, err = p.communicate()
    udp.close()
    rep = json.loads(out.strip().splitlines()[-1]) if out.strip() else {}
    return rep, err


READ = ":read:pos? 1;rate? 1;:read:pos? 2;rate? 2;:interlock? 1;:interlock? 2;*stb?"

# 1. A move.
p, s, udp = start([])
h = Host(s)
check(h.ask("*idn?").startswith("StarCal,simulated table"), "identifies itself")
check(h.ask(":interlock? 1") == "Open", "interlocks open at power-on")
check(h.ask(":mode 1,pos").startswith("ERR -221"), "a mode with the interlock open is refused")
check(h.ask(":int:close 1;:int:close 2") == "OK", "interlocks close")
check(h.ask(":mode 1,pos;:mode 2,pos") == "OK", "position mode")
check(h.ask(":dem:pos 1,30") == "OK", "a position demand")
t0 = time.time()
f = []
while time.time() - t0 < 8:
    f = h.ask(READ).split(";")
    if abs(float(f[0]) - 30) < 0.001 and abs(float(f[1])) < 0.01:
        break
    time.sleep(0.05)
took = time.time() - t0
check(len(f) == 7 and abs(float(f[0]) - 30) < 0.001, "at its demand after %.2f s (30 deg at 20 deg/s, 20 deg/s^2: 2.5 s)" % took)
check(f[4:6] == ["Closed", "Closed"], "the readback's interlocks")
check(h.ask(":dem:rate 1,5").startswith("ERR -221"), "a rate demand in position mode is refused")
check(h.ask(":dem:pos 1,400").startswith("ERR -222"), "a position beyond the range is refused")
rep, err = finish(p, s, udp)
# The host polled until it closed the link; the interlocks closed, the watchdog trips after that.
trips = [x for x in rep.get("table", {}).get("faults", []) if x.get("kind") == "watchdog"]
check(len(trips) == 1 and trips[0]["wall_ns"] - trips[0]["last_command_wall_ns"] >= 500e6,
      "no watchdog trip while the host polled, one 500 ms after it left")

# 2. The watchdog.
p, s, udp = start(["--table-interlock-closed"])
h = Host(s)
check(h.ask(":mode 1,rate;:dem:rate 1,10") == "OK", "turning at 10 deg/s")
for _ in range(8):  # 0.5 s to reach it at 20 deg/s^2; polls keep the watchdog fed
    time.sleep(0.1)
    f = h.ask(READ).split(";")
check(abs(float(f[1]) - 10) < 0.1, "rate 10 deg/s read back")
time.sleep(0.9)  # silent for 900 ms: the 500 ms watchdog trips, 0.1 s to rest at 100 deg/s^2
f = h.ask(READ).split(";")
check(f[4] == "Fault" and abs(float(f[1])) < 0.01, "after 0.9 s of silence: interlock %s, rate %s deg/s" % (f[4], f[1]))
rep, err = finish(p, s, udp)
tb = rep.get("table", {})
check(tb.get("watchdog_trips") == 1, "one watchdog trip in the report")
check(tb.get("at_rest") is True, "the table ends at rest")

# 3. The link drops mid-move.
p, s, udp = start(["--table-interlock-closed", "--table-fault", "drop@move1"], duration=7)
h = Host(s)
check(h.ask(":mode 1,pos") == "OK", "position mode")
h.ask(":dem:pos 1,90")
t0 = time.time()
gone = False
while time.time() - t0 < 10:
    try:
        if h.ask(READ) is None:
            gone = True
            break
    except OSError:
        gone = True
        break
    time.sleep(0.05)
check(gone and 2.0 < time.time() - t0 < 4.5, "the link dropped halfway through the move (%.2f s)" % (time.time() - t0))
rep, err = finish(p, s, udp)
tb = rep.get("table", {})
check(tb.get("watchdog_trips") == 1 and tb.get("at_rest") is True, "stopped by its watchdog, at rest")
drop = [x for x in tb.get("faults", []) if x.get("kind") == "drop"]
stops = tb.get("stops", [])
rests = [r for r in tb.get("rests", []) if drop and r["wall_ns"] >= drop[0]["wall_ns"]]
if drop and rests:
    dt = (rests[0]["wall_ns"] - drop[0]["wall_ns"]) * 1e-9
    check(dt < 1.0, "at rest %.3f s (wall) after the drop" % dt)
else:
    check(False, "the report has the drop and a rest after it")

# 4. A refusal.
p, s, udp = start(["--table-interlock-closed", "--table-fault", "refuse@0"])
h = Host(s)
time.sleep(0.2)
check(h.ask(":mode 1,pos") == "OK", "position mode")
r = h.ask(":dem:pos 1,10")
check(r.startswith("ERR -200"), "the injected refusal: " + r)
check(h.ask(":dem:pos 1,10") == "OK", "the next demand is accepted")
rep, err = finish(p, s, udp)

print("%d failed" % len(FAILED))
sys.exit(1 if FAILED else 0)
