#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""The second hostile-input audit (issue 23), re-runnable: its classes with cases of its own,
each run through the programs, each judged. Prints the table of docs/results.md ("Hostile input,
second audit") and every case not handled well.

usage: scripts/hostile_audit.py BUILD_DIR [--class NAME] [--verbose]

Handled well means: the exit code the case calls for (2 for a bad option, 3 for bad input or an
output that cannot be written, 0 or a verdict's 5 for input that is valid or only odd), the
message naming what the case calls for (the file and line, the field, the option), never exit 1
("internal error"), never a signal, never the 120 s timeout, no sanitizer report, and for outputs:
nothing half-written left behind, no device, FIFO or symlink replaced. Needs Python 3 and, for the
signal and live cases, a loopback network. Root is not needed (with root, character devices are
made in a private directory).
"""
import json
import os
import random
import signal
import socket
import stat
import subprocess
import sys
import tempfile
import time

BUILD = sys.argv[1] if len(sys.argv) > 1 else "build"
CLI = os.path.join(BUILD, "app", "starcal-cli")
SIMDEV = os.path.join(BUILD, "app", "starcal-simdevice")
SRC = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
ONLY = sys.argv[sys.argv.index("--class") + 1] if "--class" in sys.argv else None
VERBOSE = "--verbose" in sys.argv
rng = random.Random(23)
TMP = tempfile.mkdtemp(prefix="starcal_audit_")


def run(args, env=None, timeout=120, stdin=None):
    e = dict(os.environ)
    e.update(env or {})
    t0 = time.time()
    try:
        p = subprocess.run([CLI] + args, capture_output=True, timeout=timeout, env=e, stdin=stdin)
        return p.returncode, p.stdout.decode("utf-8", "replace"), p.stderr.decode("utf-8", "replace"), time.time() - t0
    except subprocess.TimeoutExpired:
        return -999, "", "timed out", time.time() - t0


class Tally:
    def __init__(self):
        self.rows = []  # (class, tried, handled, failures)

    def run_class(self, name, cases):
        if ONLY and ONLY != name:
            return
        tried = handled = 0
        bad = []
        for what, fn in cases:
            tried += 1
            try:
                ok, why = fn()
            except Exception as ex:  # a broken case is a failure of the audit, shown
                ok, why = False, "audit error: %r" % ex
            if ok:
                handled += 1
            else:
                bad.append("%s: %s" % (what, why))
            if VERBOSE:
                print("  %s %s: %s" % ("ok  " if ok else "FAIL", what, why[:200]), file=sys.stderr)
        self.rows.append((name, tried, handled, bad))
        print("%-28s %4d tried, %4d handled well" % (name, tried, handled), file=sys.stderr)


def judged(rc, err, codes, names=(), t=0.0):
    if rc == -999:
        return False, "timed out"
    if rc < 0:
        return False, "killed by signal %d" % -rc
    if "internal error" in err or "runtime error" in err or "AddressSanitizer" in err:
        return False, "rc %d: %s" % (rc, err.strip()[:300])
    if rc not in codes:
        return False, "rc %d (expected %s): %s" % (rc, codes, err.strip()[:300])
    if rc in (2, 3):
        for n in names:
            if n not in err:
                return False, "rc %d, message lacks %r: %s" % (rc, n, err.strip()[:300])
    return True, "rc %d in %.2f s" % (rc, t)


def write(name, data, mode="w"):
    p = os.path.join(TMP, name)
    with open(p, mode) as f:
        f.write(data)
    return p


# ------------------------------------------------------------------------------------------ scenario
def scenario_json():
    rc, out, err, _ = run(["scenario", "--preset", "paper-group1"])
    assert rc == 0, err
    return json.loads(out)


def numeric_paths(j, prefix=""):
    if isinstance(j, dict):
        for k, v in j.items():
            yield from numeric_paths(v, prefix + "." + k if prefix else k)
    elif isinstance(j, list):
        if j and all(isinstance(x, (int, float)) for x in j):
            yield prefix, j
        else:
            for i, v in enumerate(j):
                yield from numeric_paths(v, "%s[%d]" % (prefix, i))
    elif isinstance(j, (int, float)) and not isinstance(j, bool):
        yield prefix, j


def set_path(j, path, value):
    import re
    parts = re.findall(r"[^.\[\]]+|\[\d+\]", path)
    cur = j
    for p in parts[:-1]:
        cur = cur[int(p[1:-1])] if p.startswith("[") else cur[p]
    last = parts[-1]
    if last.startswith("["):
        cur[int(last[1:-1])] = value
    else:
        cur[last] = value


EXTREMES = [1e308, -1e308, 1e-300, -1.0, 0.0, "x", None, [], {"a": 1}, True, 4294967297, -9223372036854775808]


def scenario_cases(prefixes=None, exclude=()):
    base = scenario_json()
    cases = []
    for path, v in numeric_paths(base):
        if path.startswith("plan") or (prefixes and not path.startswith(prefixes)) or path.startswith(exclude):
            continue
        leaf = path.split(".")[-1].split("[")[0]
        for x in EXTREMES:
            def f(path=path, x=x, leaf=leaf):
                j = json.loads(json.dumps(base))
                set_path(j, path, x)
                p = write("sc.json", json.dumps(j))
                rc, out, err, t = run(["scenario", "--scenario", p])
                return judged(rc, err, (0, 3), (leaf,), t)
            cases.append(("%s = %r" % (path, x), f))
    # Text the parser must refuse, naming line and column: syntax, depth, duplicates, 1e309, BOM-less junk.
    for text, names in [("{\"seed\": 1,}", ("sc.json:1:",)), ("[" * 100000 + "]" * 100000, ("nested deeper",)),
                        ("{\"seed\": 1, \"seed\": 2}", ("twice",)), ("{\"imu\": {\"rate_hz\": 1e309}}", ("1e309",)),
                        ("\xff\xfe{}", ("sc.json",)), ("", ("sc.json",)), ("{\"unknown_key\": 1}", ("unknown_key",))]:
        def f(text=text, names=names):
            p = write("sc.json", text, "w" if isinstance(text, str) else "wb")
            rc, out, err, t = run(["scenario", "--scenario", p])
            return judged(rc, err, (3,), names, t)
        cases.append(("text %r" % text[:20], f))
    return cases


# ------------------------------------------------------------------------------------------ plan
def plan_cases():
    cases = []
    bad_segments = [
        {"type": "hold", "duration_s": 0}, {"type": "hold", "duration_s": -1}, {"type": "hold", "duration_s": 1e308},
        {"type": "hold", "duration_s": 1e-300}, {"type": "hold", "duration_s": "x"}, {"type": "hold"},
        {"type": "hold", "until_s": -5}, {"type": "hold", "duration_s": 1, "until_s": 2},
        {"type": "rotate", "axis": "w", "rate_deg_s": 1, "duration_s": 1},
        {"type": "rotate", "axis": [0, 0, 0], "rate_deg_s": 1, "duration_s": 1},
        {"type": "rotate", "axis": "z", "rate_deg_s": 0, "duration_s": 1},
        {"type": "rotate", "axis": "z", "rate_deg_s": 1e308, "duration_s": 1},
        {"type": "rotate", "axis": "z", "rate_deg_s": 1, "angle_deg": -10},
        {"type": "rotate", "axis": "z", "rate_deg_s": 1, "angle_deg": 1e308},
        {"type": "rotate_to", "attitude_deg": [0, 1e308, 0], "max_rate_deg_s": 1},
        {"type": "rotate_to", "attitude_deg": [0, 0, 0], "max_rate_deg_s": -1},
        {"type": "rotate_to", "attitude_deg": [0, 0], "max_rate_deg_s": 1},
        {"type": "point_at", "star": "HR999999"}, {"type": "point_at"}, {"type": "spin"}, {"type": 5}, [],
        {"type": "hold", "duration_s": 1, "label": "x" * 100000},
    ]
    for seg in bad_segments:
        def f(seg=seg):
            p = write("plan.json", json.dumps({"plan": {"segments": [{"type": "hold", "duration_s": 10}, seg]}}))
            rc, out, err, t = run(["scenario", "--scenario", p])
            return judged(rc, err, (0, 3), ("segments",), t)
        cases.append(("segment %s" % json.dumps(seg)[:60], f))
    for n in (10000, 10001, 200000):
        def f(n=n):
            segs = [{"type": "hold", "duration_s": 0.01}] * n
            p = write("plan.json", json.dumps({"plan": {"segments": segs}}))
            rc, out, err, t = run(["scenario", "--scenario", p])
            if t > 30:
                return False, "%.1f s" % t
            return judged(rc, err, (0,) if n <= 10000 else (3,), ("10000",), t)
        cases.append(("%d segments" % n, f))
    def big():
        p = os.path.join(TMP, "big.json")
        with open(p, "w") as f:
            f.write("{\"plan\": {\"segments\": [" + ",".join(["{\"type\": \"hold\", \"duration_s\": 0.01}"] * 500000) + "]}}")
        rc, out, err, t = run(["scenario", "--scenario", p])
        return judged(rc, err, (3,), ("MiB",), t)
    cases.append(("a 19 MB plan file", big))
    def endless():
        rc, out, err, t = run(["scenario", "--scenario", "/dev/zero"])
        return judged(rc, err, (3,), ("/dev/zero",), t)
    cases.append(("/dev/zero as the scenario", endless))
    return cases


# ------------------------------------------------------------------------------------------ sky
def sky_cases():
    good = ["--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z"]
    cases = []
    variants = [
        (["--site", "1e308,0,0", "--utc", "2025-06-15T14:00:00Z"], (2, 3), ("--site",)),
        (["--site", "nan,0,0", "--utc", "2025-06-15T14:00:00Z"], (2,), ("--site",)),
        (["--site", "0,91,0", "--utc", "2025-06-15T14:00:00Z"], (2, 3), ("--site",)),
        (["--site", "0,0", "--utc", "2025-06-15T14:00:00Z"], (2,), ("--site",)),
        (["--site", "0,0,0", "--utc", "2025-13-45T99:00:00Z"], (2, 3), ("UTC", "2025-13-45")),
        (["--site", "0,0,0", "--utc", "1800-01-01T00:00:00Z"], (2, 3), ("UTC", "1800")),
        (["--site", "0,0,0", "--utc", "x"], (2, 3), ("UTC 'x'",)),
        (good + ["--star", "HR99999999"], (3,), ("HR99999999",)),
        (good + ["--star", "\x1b[31m"], (3,), ("star",)),
        (good + ["--catalog", "/dev/null"], (3,), ("/dev/null",)),
        (good + ["--catalog", TMP], (3,), ("directory",)),
        (good + ["--field-deg", "0,0"], (2, 3), ("--field-deg",)),
        (good + ["--field-deg", "5,5", "--boresight", "0,1e308"], (2, 3), ("--boresight",)),
        (good + ["--count", "0"], (2,), ("--count",)),
        (good + ["--pressure", "1e308"], (2, 3), ("--pressure",)),
        (good + ["--eop", "/dev/null"], (3,), ("/dev/null",)),
        (good + ["--dut1", "5"], (2, 3), ("--dut1",)),
        (good + ["--json", TMP], (3,), ("directory",)),
        (good + ["stray"], (2,), ("stray",)),
    ]
    for args, codes, names in variants:
        def f(args=args, codes=codes, names=names):
            rc, out, err, t = run(["sky"] + args)
            return judged(rc, err, codes, names, t)
        cases.append(("sky " + " ".join(args)[:60], f))
    return cases


# ------------------------------------------------------------------------------------------ CLI options
def option_cases():
    cases = []
    cmds = {
        "run": ["--preset", "paper-group1", "--quiet"], "montecarlo": ["--preset", "paper-group1", "--runs", "1"],
        "observability": ["--preset", "paper-group1"], "design": ["--preset", "paper-group1", "--target", "alpha=1"],
        "replay": [os.path.join(SRC, "tests/fuzz/corpus/recording/short-hold-v2.rec")],
        "live": ["--listen", "udp://127.0.0.1:0", "--preset", "paper-group1", "--idle", "0.5"],
    }
    for cmd, base in cmds.items():
        for extra, names in [(["--bogus"], ("--bogus",)), (["extra"], ("extra",)), (["--json"], ("--json",)),
                             (["--target", "alpha_q=1"], ("--target",)), (["--target", "alpha_z=nan"], ("--target",)),
                             (["--seed", "-1"], ("--seed",)), (["--seed", "1e999"], ("--seed",)),
                             (["--preset", "nope"], ("nope",))]:
            if cmd == "replay" and extra[0] in ("--preset", "--seed"):
                names = ("unknown option",)  # replay takes its scenario from the recording
            def f(cmd=cmd, base=base, extra=extra, names=names):
                b = list(base)
                if extra[0] == "--preset" and "--preset" in b:
                    del b[b.index("--preset"):b.index("--preset") + 2]
                rc, out, err, t = run([cmd] + b + extra, timeout=60)
                return judged(rc, err, (2, 3), names, t)
            cases.append(("%s %s" % (cmd, " ".join(extra)), f))
    for extra in (["--duration", "nan"], ["--idle", "-1"], ["--reorder-ms", "1e999"], ["--max-bridge", "2.5"],
                  ["--imu-clock-ppm", "inf"], ["--listen", "udp://300.0.0.1:1"], ["--listen", "bogus://x"]):
        def f(extra=extra):
            rc, out, err, t = run(["live", "--listen", "udp://127.0.0.1:0", "--preset", "paper-group1"] + extra, timeout=30)
            return judged(rc, err, (2, 3), (extra[0],) if extra[0] != "--listen" else (), t)
        cases.append(("live " + " ".join(extra), f))
    return cases


# ------------------------------------------------------------------------------------------ design
def design_cases():
    cases = []
    for extra, codes, names in [
            (["--target", "alpha=-1"], (2, 3), ("--target",)), (["--target", "alpha=1e-300"], (2, 3, 6), ()),
            (["--target", "alpha=1", "--table", "four-axis"], (2, 3), ("--table",)),
            (["--target", "alpha=1", "--axes", "w"], (2, 3), ("--axes",)),
            (["--target", "alpha=1", "--max-rate", "nan"], (2,), ("--max-rate",)),
            (["--target", "alpha=1", "--max-accel", "-5"], (2, 3), ("--max-accel",)),
            (["--target", "alpha=1", "--settle", "1e308"], (2, 3), ("--settle",)),
            (["--target", "alpha=1", "--max-duration", "0"], (2, 3), ("--max-duration",)),
            (["--target", "alpha=1", "--margin", "0.95"], (2, 3), ("--margin",)),
            (["--target", "eps=1e-9", "--max-duration", "100"], (6, 3), ())]:
        def f(extra=extra, codes=codes, names=names):
            rc, out, err, t = run(["design", "--preset", "paper-group1", "--quiet"] + extra, timeout=120)
            return judged(rc, err, codes, names, t)
        cases.append(("design " + " ".join(extra), f))
    return cases


# ------------------------------------------------------------------------------------------ recordings
def recording_cases():
    src = os.path.join(SRC, "tests/fuzz/corpus/recording/short-hold-v2.rec")
    data = open(src, "rb").read()
    hl = int.from_bytes(data[12:16], "little")
    cases = []
    # Flips of one digit in the header JSON: refused (CRC), exit 3 naming the header.
    digits = [i for i in range(16, 16 + hl) if 48 <= data[i] <= 57]
    for i in rng.sample(digits, 25):
        def f(i=i):
            b = bytearray(data)
            b[i] = 48 + (b[i] - 48 + 1) % 10
            p = write("flip.rec", bytes(b), "wb")
            rc, out, err, t = run(["replay", p, "--quiet"])
            return judged(rc, err, (3,), ("header", "CRC"), t)
        cases.append(("header digit at byte %d" % i, f))
    # Bit flips in the body: exit 3 naming the record and byte offset.
    for i in rng.sample(range(16 + hl + 4, len(data) - 30), 30):
        def f(i=i):
            b = bytearray(data)
            b[i] ^= 1 << rng.randrange(8)
            p = write("flip.rec", bytes(b), "wb")
            rc, out, err, t = run(["replay", p, "--quiet"])
            return judged(rc, err, (3,), ("record", "byte offset"), t)
        cases.append(("body bit at byte %d" % i, f))
    # Cuts: replayed to the cut and said.
    for n in sorted(rng.sample(range(16 + hl + 4, len(data)), 15)):
        def f(n=n):
            p = write("cut.rec", data[:n], "wb")
            rc, out, err, t = run(["replay", p, "--quiet"])
            ok, why = judged(rc, err, (0, 5), (), t)
            if ok and "incomplete" not in err and "partial record" not in err:
                return False, "cut at %d not said: %s" % (n, err[-200:])
            return ok, why
        cases.append(("cut at byte %d" % n, f))
    # Header cut, junk files, a directory, the previous format version, crafted bodies.
    for what, b, codes, names in [
            ("header cut", data[:40], (3,), ("header",)), ("empty file", b"", (3,), ("STARCALR",)),
            ("random bytes", bytes(rng.randrange(256) for _ in range(5000)), (3,), ("STARCALR",)),
            ("version 3", data[:8] + b"\x03\0\0\0" + data[12:], (3,), ("version",))]:
        def f(b=b, codes=codes, names=names):
            p = write("junk.rec", b, "wb")
            rc, out, err, t = run(["replay", p, "--quiet"])
            return judged(rc, err, codes, names, t)
        cases.append((what, f))
    def v1():
        rc, out, err, t = run(["replay", os.path.join(SRC, "tests/fuzz/corpus/recording/short-hold.rec"), "--quiet"])
        ok, why = judged(rc, err, (0, 5), (), t)
        return (ok and "version 1" in err), why if ok else why
    cases.append(("format version 1", v1))
    def directory():
        rc, out, err, t = run(["replay", TMP])
        return judged(rc, err, (3,), ("is a directory",), t)
    cases.append(("a directory", directory))
    for step, length in ((64, 1 << 20), (8, 1 << 21)):
        def f(step=step, length=length):
            unit = bytearray(b"\x55" * step)
            unit[0:8] = bytes([1, 0, 0, 0]) + length.to_bytes(4, "little")
            p = write("crafted.rec", data[:16 + hl + 4] + bytes(unit) * ((4 << 20) // step), "wb")
            rc, out, err, t = run(["replay", p, "--quiet"])
            ok, why = judged(rc, err, (3,), ("record",), t)
            return (ok and t < 20), why
        cases.append(("crafted 4 MB body, a head every %d bytes" % step, f))
    return cases


# ------------------------------------------------------------------------------------------ device logs
def logs_base():
    imu = ["t[s] dtheta_x[rad] dtheta_y[rad] dtheta_z[rad] dv_x[m/s] dv_y[m/s] dv_z[m/s]"]
    for k in range(1, 1001):
        imu.append("%.2f 1e-7 2e-7 7e-7 1e-5 2e-5 0.0980665" % (1000 + k * 0.01))
    stars = ["t[s] code id u_x u_y u_z sigma[arcsec]"] + ["%.2f 0 0 0 0 1 3" % (1000 + k) for k in range(1, 11)]
    att = ["t[s] q_w q_x q_y q_z sigma_x[arcsec] sigma_y[arcsec] sigma_z[arcsec] frame"] + \
          ["%.2f 1 0 0 0 1 1 8 gcrs" % (1000 + k) for k in range(1, 11)]
    sync = ["device[s] tai[s] accuracy[ns] clock"] + ["%d %d 50 both" % (1000 + k, 1750000000 + k) for k in range(1, 11)]
    return imu, stars, att, sync


def import_case(imu, stars, sync=None, extra=(), codes=(3,), names=()):
    i = write("imu.txt", "\n".join(imu) + "\n") if isinstance(imu, list) else imu
    s = write("stars.txt", "\n".join(stars) + "\n") if isinstance(stars, list) else stars
    args = ["import", "--imu", i, "--stars", s, "--preset", "paper-group1", "--quiet", "--out",
            os.path.join(TMP, "out%d.scr" % rng.randrange(1 << 30))] + list(extra)
    if sync is not None:
        args += ["--sync", write("sync.txt", "\n".join(sync) + "\n") if isinstance(sync, list) else sync]
    rc, out, err, t = run(args)
    return judged(rc, err, codes, names, t)


def log_cases():
    imu, stars, att, sync = logs_base()
    cases = []
    bad_imu_tokens = ["x", "nan", "inf", "1e309", "999e", "1001.01e0junk", "--1", "0x10", "1e308", "-1e308", ""]
    for tok in bad_imu_tokens:
        for col in (0, 3, 6):
            def f(tok=tok, col=col):
                lines = list(imu)
                fields = lines[5].split()
                fields[col] = tok
                lines[5] = " ".join(fields)
                ok, why = import_case(lines, stars, codes=(3,), names=("imu.txt:6:",))
                return ok, why
            cases.append(("IMU column %d = %r" % (col + 1, tok), f))
    for what, edit, names in [
            ("30-digit time", lambda l: l[:1] + ["123456789012345678901234567890" + l[1][7:]] + l[2:], ("imu.txt:2:",)),
            ("samples spanning 2^64 ns", lambda l: l[:1] + ["-9000000000" + l[1][7:]] + l[2:], ("imu.txt:2:",)),
            ("time going back", lambda l: l[:10] + [l[3]] + l[10:], ("imu.txt:11:",)),
            ("a field missing", lambda l: l[:7] + [" ".join(l[7].split()[:-1])] + l[8:], ("imu.txt:8:",)),
            ("no header (KF-GINS-like, 3 lines)", lambda l: l[1:4], None),
            ("unknown unit", lambda l: [l[0].replace("[rad]", "[furlong]", 1)] + l[1:], ("imu.txt:1:",)),
            ("empty", lambda l: [], ("no data",)),
            ("one sample", lambda l: l[:2], ("fewer than 2",)),
            ("BOM", lambda l: ["\ufeff" + l[0]] + l[1:], None),
            ("huge line", lambda l: l[:3] + ["1" * 100000] + l[3:], ("imu.txt:4:", "longer than")),
            ("accelerometer 1e308 g", None, ("imu.txt:3:",))]:
        def f(edit=edit, names=names, what=what):
            if what == "accelerometer 1e308 g":
                lines = ["t[s] gyro_x[rad/s] gyro_y[rad/s] gyro_z[rad/s] accel_x[g] accel_y[g] accel_z[g]",
                         "1000.01 0 0 0 0 0 1", "1000.02 0 0 0 0 0 1e308", "1000.03 0 0 0 0 0 1"]
            else:
                lines = edit(list(imu))
            if names is None:
                return import_case(lines, stars, codes=(0, 3))
            return import_case(lines, stars, codes=(3,), names=names)
        cases.append(("IMU log: " + what, f))
    for what, fname, names in [("a directory", TMP, ("is a directory",)), ("/dev/null", "/dev/null", ("no data",)),
                               ("/dev/urandom", "/dev/urandom", ("/dev/urandom:",)), ("missing", "/nonexistent/x", ("cannot open",))]:
        def f(fname=fname, names=names):
            return import_case(fname, stars, codes=(3,), names=names)
        cases.append(("IMU log is " + what, f))
        def g(fname=fname, names=names):
            return import_case(imu, fname, codes=(3,), names=names if fname != "/dev/urandom" else ("/dev/urandom:",))
        cases.append(("star log is " + what, g))
    def sparse():
        p = os.path.join(TMP, "sparse.txt")
        with open(p, "wb") as f:
            f.truncate(512 << 20)
        t0 = time.time()
        ok, why = import_case(p, stars, codes=(3,), names=("sparse.txt:1:",))
        return ok and time.time() - t0 < 10, why
    cases.append(("512 MB sparse IMU log", sparse))
    for tok, col in [("x", 3), ("2", 3), ("-1", 6), ("1e9", 6), ("hrx", 1), ("7", 1), ("1e40", 2), ("TYC1-2", 2)]:
        def f(tok=tok, col=col):
            lines = list(stars)
            fields = lines[3].split()
            if col == 2:
                fields[1] = "tyc" if tok.startswith("TYC") else "2"
                fields[2] = tok
            else:
                fields[col] = tok
            lines[3] = " ".join(fields)
            return import_case(imu, lines, codes=(3,), names=("stars.txt:4:",))
        cases.append(("star column %d = %r" % (col + 1, tok), f))
    def many():
        lines = [stars[0]] + ["1001.00 0 0 0 0 1 3"] * 1800
        return import_case(imu, lines, codes=(3,), names=("stars.txt:1726:", "1724"))
    cases.append(("1800 stars in one frame", many))
    def offset():
        return import_case(imu, [stars[0], "3999999999 0 0 0 0 1 3"], extra=["--star-offset-ms", "1e9"], codes=(3,),
                           names=("stars.txt:2", "--star-offset-ms"))
    cases.append(("star time + --star-offset-ms beyond 126 years", offset))
    return cases


def attitude_cases():
    imu, stars, att, sync = logs_base()
    cases = []
    for what, edit, names in [
            ("quaternion not unit", lambda f: f.__setitem__(1, "0.9"), ("stars.txt:4:",)),
            ("quaternion nan", lambda f: f.__setitem__(2, "nan"), ("stars.txt:4:",)),
            ("sigma 0", lambda f: f.__setitem__(5, "0"), ("stars.txt:4:",)),
            ("sigma 1e308 arcsec", lambda f: f.__setitem__(5, "1e308"), ("stars.txt:4:",)),
            ("sigma 1e-300 arcsec", lambda f: f.__setitem__(5, "1e-300"), ("stars.txt:4:",)),
            ("sigma -1", lambda f: f.__setitem__(5, "-1"), ("stars.txt:4:",)),
            ("frame unknown", lambda f: f.__setitem__(8, "j2000"), ("stars.txt:4:",)),
            ("time repeated", lambda f: f.__setitem__(0, "1002.00"), ("stars.txt:4:",))]:
        def f(edit=edit, names=names):
            lines = list(att)
            fields = lines[3].split()
            edit(fields)
            lines[3] = " ".join(fields)
            return import_case(imu, lines, codes=(3,), names=names)
        cases.append(("attitude: " + what, f))
    cov = "t[s] q_w q_x q_y q_z c_xx[rad2] c_xy[rad2] c_xz[rad2] c_yy[rad2] c_yz[rad2] c_zz[rad2]"
    for what, c, codes in [("diag 1e308", "1e308 0 0 1e308 0 1e308", (3,)), ("diag 1e-300", "1e-300 0 0 1e-300 0 1e-300", (3,)),
                           ("not positive definite", "1e-10 2e-10 0 1e-10 0 1e-10", (3,)),
                           ("good", "1e-10 0 0 1e-10 0 1e-10", (0,))]:
        def f(c=c, codes=codes):
            lines = [cov] + ["%.2f 1 0 0 0 %s" % (1000 + k, c) for k in range(1, 11)]
            return import_case(imu, lines, codes=codes, names=("stars.txt:2:",))
        cases.append(("attitude covariance " + what, f))
    return cases


def clock_cases():
    imu, stars, att, sync = logs_base()
    cases = []
    for what, lines, names in [
            ("gps near 2^63", ["device[s] gps[s]", "1001 9223372036", "1002 9223372037"], ("sync.txt:2:",)),
            ("tai 1e30", ["device[s] tai[s]", "1001 1e30"], ("sync.txt:2:",)),
            ("utc bad", ["device[s] utc[iso]", "1001 2025-02-30T25:61:00Z"], ("sync.txt:2:",)),
            ("utc 2199", ["device[s] utc[iso]", "1001 2199-01-01T00:00:00Z"], ("sync.txt:2:",)),
            ("accuracy negative", ["device[s] tai[s] accuracy[ns]", "1001 1750000001 -5"], ("sync.txt:2:",)),
            ("accuracy 5 s", ["device[s] tai[s] accuracy[s]", "1001 1750000001 5"], ("sync.txt:2:",)),
            ("clock unknown", ["device[s] tai[s] clock", "1001 1750000001 gps"], ("sync.txt:2:",)),
            ("two references", ["device[s] tai[s] gps[s]", "1001 1 2"], ("sync.txt:1:",)),
            ("device 30 digits", ["device[s] tai[s]", "123456789012345678901234567890 1750000001"], ("sync.txt:2:",))]:
        def f(lines=lines, names=names):
            return import_case(imu, stars, lines, codes=(3,), names=names)
        cases.append(("clock pairs: " + what, f))
    def extreme():
        lines = ["device[s] tai[s] clock", "-3999999999 3999999999 stars", "1001 3999999990 imu", "1002 3999999991 imu"]
        return import_case(imu, stars, lines, codes=(0, 3))
    cases.append(("clock pairs: extreme star clock", extreme))
    return cases


def axis_cases():
    imu, stars, att, sync = logs_base()
    cases = []
    for spec in ["x,y", "y,y,z", "-x,y,z", "1,0,0,0,1,0,0,0,-1", "1,0,0,0,1,0,0,0,2", "nan,0,0,0,1,0,0,0,1", "abc",
                 "", "1e308,0,0,0,1,0,0,0,1", "w,x,y"]:
        for opt in ("--imu-axes", "--star-axes"):
            def f(spec=spec, opt=opt):
                return import_case(imu, stars, extra=[opt, spec], codes=(2, 3), names=(opt,))
            cases.append(("%s %r" % (opt, spec), f))
    return cases


# ------------------------------------------------------------------------------------------ live traffic
def free_port():
    s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
    s.bind(("127.0.0.1", 0))
    p = s.getsockname()[1]
    s.close()
    return p


def live_session(sender, extra=(), idle="2", env=None, sig=None, after=2.0, js=None):
    port = free_port()
    js = js or os.path.join(TMP, "live%d.json" % port)
    e = dict(os.environ)
    e.update(env or {})
    p = subprocess.Popen([CLI, "live", "--listen", "udp://127.0.0.1:%d" % port, "--preset", "paper-group1", "--idle",
                          idle, "--quiet", "--json", js] + list(extra), stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=e)
    time.sleep(0.7)
    t = sender(port)
    if sig:
        time.sleep(after)
        p.send_signal(sig)
    try:
        out, err = p.communicate(timeout=120)
    except subprocess.TimeoutExpired:
        p.kill()
        return -999, "", "timed out", None
    if t is not None:
        t.wait()
    summary = json.load(open(js)) if os.path.exists(js) else None
    return p.returncode, out.decode(), err.decode("utf-8", "replace"), summary


def simdev(args):
    return lambda port: subprocess.Popen([SIMDEV, "--preset", "paper-group1", "--to", "udp://127.0.0.1:%d" % port] + args,
                                         stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def garbage(kind):
    def send(port):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        for k in range(3000):
            if kind == "random":
                b = bytes(rng.randrange(256) for _ in range(rng.randrange(1, 1400)))
            elif kind == "syncs":
                b = b"\xeb\x90" * rng.randrange(1, 700)
            else:
                b = b"\xeb\x90\x01\x01" + bytes(22) + bytes(rng.randrange(256) for _ in range(200))
            s.sendto(b, ("127.0.0.1", port))
        s.close()
        return None
    return send


def live_cases():
    cases = []
    for what, sender, codes in [
            ("all faults", simdev(["--speed", "200", "--drop", "0.02", "--duplicate", "0.02", "--reorder", "0.02",
                                   "--corrupt", "0.02", "--bad-stars", "0.05"]), (0, 4, 5)),
            ("clock jump", simdev(["--speed", "200", "--clock-jump", "3"]), (0, 4, 5)),
            ("attitude output", simdev(["--speed", "200", "--star-output", "attitude"]), (0, 4, 5)),
            ("random datagrams", garbage("random"), (0, 4, 5)), ("sync words", garbage("syncs"), (0, 4, 5)),
            ("headers with junk", garbage("headers"), (0, 4, 5))]:
        def f(sender=sender, codes=codes):
            rc, out, err, s = live_session(sender)
            ok, why = judged(rc, err, codes)
            if ok and s is None:
                return False, "no summary"
            return ok, why
        cases.append(("live: " + what, f))
    return cases


# ------------------------------------------------------------------------------------------ signals
def signal_cases():
    cases = []
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        def f(sig=sig):
            rec = os.path.join(TMP, "sig%d.scr" % sig)
            if os.path.exists(rec):
                os.remove(rec)
            rc, out, err, s = live_session(simdev(["--speed", "100"]), ["--record", rec], idle="30", sig=sig)
            if rc != 130 or s is None or s.get("signal") != signal.Signals(sig).name:
                return False, "rc %d, summary %s: %s" % (rc, s is not None, err[-200:])
            r = run(["replay", rec, "--quiet"])
            if r[0] not in (0, 5) or "incomplete" in r[2] or "partial" in r[2]:
                return False, "replay rc %d: %s" % (r[0], r[2][-200:])
            return True, "rc 130, summary, closed recording"
        cases.append(("live + %s" % signal.Signals(sig).name, f))
    def kill9():
        rec = os.path.join(TMP, "kill.scr")
        if os.path.exists(rec):
            os.remove(rec)
        rc, out, err, s = live_session(simdev(["--speed", "100"]), ["--record", rec], idle="30", sig=signal.SIGKILL)
        r = run(["replay", rec, "--quiet"])
        ok = r[0] in (0, 5) and "incomplete" in r[2] and "s of IMU data" in r[2]
        return ok, "replay rc %d: %s" % (r[0], r[2][-200:])
    cases.append(("live + SIGKILL, then replay", kill9))
    return cases


# ------------------------------------------------------------------------------------------ outputs
def output_commands(rec_in):
    imu, stars, att, sync = logs_base()
    i = write("oimu.txt", "\n".join(imu) + "\n")
    s = write("ostars.txt", "\n".join(stars) + "\n")
    logs = ["--imu", i, "--stars", s, "--preset", "paper-group1", "--quiet"]
    return [
        ("run --json", lambda f: ["run", "--preset", "paper-group1", "--quiet", "--json", f]),
        ("run --out", lambda f: ["run", "--preset", "paper-group1", "--quiet", "--out", f]),
        ("scenario --out", lambda f: ["scenario", "--preset", "paper-group1", "--out", f]),
        ("montecarlo --json", lambda f: ["montecarlo", "--preset", "paper-group1", "--runs", "1", "--quiet", "--json", f]),
        ("montecarlo --csv", lambda f: ["montecarlo", "--preset", "paper-group1", "--runs", "1", "--quiet", "--csv", f]),
        ("observability --json", lambda f: ["observability", "--preset", "paper-group1", "--json", f]),
        ("stars --json", lambda f: ["stars", "--preset", "sky-wide", "--json", f]),
        ("design --json", lambda f: ["design", "--preset", "paper-group1", "--target", "alpha=30", "--quiet", "--json", f]),
        ("sky --json", lambda f: ["sky", "--site", "108.9,34.2,400", "--utc", "2025-06-15T14:00:00Z", "--json", f]),
        ("replay --json", lambda f: ["replay", rec_in, "--quiet", "--json", f]),
        ("import --out", lambda f: ["import", "--out", f] + logs),
        ("import --json", lambda f: ["import", "--out", os.path.join(TMP, "imp%d.scr" % rng.randrange(1 << 30)), "--json", f] + logs),
        ("calibrate --out", lambda f: ["calibrate", "--out", f] + logs),
        ("calibrate --json", lambda f: ["calibrate", "--json", f] + logs),
    ]


def disk_cases():
    rec_in = os.path.join(SRC, "tests/fuzz/corpus/recording/short-hold-v2.rec")
    cases = []
    for what, args in output_commands(rec_in):
        def f(args=args, what=what):
            d = tempfile.mkdtemp(dir=TMP)
            target = os.path.join(d, "o.dat" if what != "run --out" else "odir")
            rc, out, err, t = run(args(target), env={"STARCAL_TEST_WRITE_LIMIT": "100:" + d})
            ok, why = judged(rc, err, (3,), ("No space left on device",), t)
            left = [x for x in os.listdir(d) if not (what == "run --out" and x == "odir")]
            if what == "run --out" and os.path.isdir(target):
                left += os.listdir(target)
            if ok and left:
                return False, "left behind: %s" % left
            return ok, why
        cases.append(("full disk: " + what, f))
    for what, extra, env in [("live --record", ["--record"], "300000:"), ("live --json", [], "100:")]:
        def f(extra=extra, env=env, what=what):
            d = tempfile.mkdtemp(dir=TMP)
            target = os.path.join(d, "o.dat")
            rc, out, err, s = live_session(simdev(["--speed", "200"]), extra + [target] if extra else [],
                                          env={"STARCAL_TEST_WRITE_LIMIT": env + d},
                                          js=None if extra else target)
            if what == "live --json":
                return judged(rc, err, (3,), ("No space left",))
            ok, why = judged(rc, err, (3,), ("No space left", "records kept"))
            if ok and (s is None or not s["recording"].get("error")):
                return False, "the summary does not say what was kept"
            return ok, why
        cases.append(("full disk: " + what, f))
    if os.path.exists("/dev/full"):
        for what, args in output_commands(rec_in):
            if what == "run --out":
                continue
            def f(args=args):
                rc, out, err, t = run(args("/dev/full"))
                ok, why = judged(rc, err, (3,), ("/dev/full", "No space left"), t)
                if not stat.S_ISCHR(os.lstat("/dev/full").st_mode):
                    return False, "/dev/full replaced"
                return ok, why
            cases.append(("/dev/full: " + what, f))
    return cases


def path_cases():
    rec_in = os.path.join(SRC, "tests/fuzz/corpus/recording/short-hold-v2.rec")
    cases = []
    for what, args in output_commands(rec_in):
        if what == "run --out":
            continue
        def link(args=args, what=what):
            d = tempfile.mkdtemp(dir=TMP)
            target = os.path.join(d, "target")
            if what not in ("import --out", "calibrate --out"):
                open(target, "w").write("old")
            l = os.path.join(d, "link")
            os.symlink(target, l)
            rc, out, err, t = run(args(l))
            ok, why = judged(rc, err, (0, 5), (), t)
            if ok and not (os.path.islink(l) and os.path.getsize(target) > 3):
                return False, "link replaced or target not written"
            return ok, why
        cases.append(("symlink: " + what, link))
        def fifo(args=args, what=what):
            d = tempfile.mkdtemp(dir=TMP)
            fp = os.path.join(d, "fifo")
            os.mkfifo(fp)
            reader = subprocess.Popen(["sh", "-c", "cat '%s' > '%s.copy'" % (fp, fp)])
            rc, out, err, t = run(args(fp))
            try:
                reader.wait(timeout=30)
            except subprocess.TimeoutExpired:
                reader.kill()
                return False, "nothing written into the FIFO"
            ok, why = judged(rc, err, (0, 5), (), t)
            if ok and not (stat.S_ISFIFO(os.lstat(fp).st_mode) and os.path.getsize(fp + ".copy") > 3):
                return False, "FIFO replaced or empty"
            return ok, why
        cases.append(("FIFO: " + what, fifo))
        def dev(args=args):
            d = tempfile.mkdtemp(dir=TMP)
            node = os.path.join(d, "null")
            if os.geteuid() == 0:
                os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))
            else:
                node = "/dev/null"
            rc, out, err, t = run(args(node))
            ok, why = judged(rc, err, (0, 5), (), t)
            if not stat.S_ISCHR(os.lstat(node).st_mode):
                return False, "the device was replaced"
            return ok, why
        cases.append(("character device: " + what, dev))
        def directory(args=args):
            rc, out, err, t = run(args(TMP))
            return judged(rc, err, (3,), ("directory",), t)
        cases.append(("directory: " + what, directory))
    return cases


# ------------------------------------------------------------------------------------------ UB probes
def ub_cases():
    # Inputs that were signed overflow or inf before (the sanitizer build aborts on any); here they
    # must be refused or handled. Run this script with BUILD_DIR = the sanitizer build to probe UB.
    imu, stars, att, sync = logs_base()
    cases = []
    for what, i, s, c in [
            ("IMU times -4e9 and +4e9 s", imu[:2] + ["3999999999" + imu[2][7:]], stars, None),
            ("star times before the IMU's", imu, [stars[0], "-3999999999 0 0 0 0 1 3"], None),
            ("clock pairs across the range", imu, stars, ["device[s] tai[s]", "-3999999999 3999999999", "3999999999 -3999999999"])]:
        def f(i=i, s=s, c=c):
            return import_case(i, s, c, codes=(0, 3))
        cases.append((what, f))
    return cases


def main():
    if not os.path.exists(CLI):
        sys.exit("no %s (give the build directory)" % CLI)
    t = Tally()
    t.run_class("scenario values", scenario_cases(exclude=("verdict", "filter")))
    t.run_class("verdict.* and filter.* keys", scenario_cases(prefixes=("verdict", "filter")))
    t.run_class("plan", plan_cases())
    t.run_class("sky", sky_cases())
    t.run_class("CLI options", option_cases())
    t.run_class("design options", design_cases())
    t.run_class("recordings (damaged)", recording_cases())
    t.run_class("device logs (IMU, stars)", log_cases())
    t.run_class("attitude logs", attitude_cases())
    t.run_class("clock logs", clock_cases())
    t.run_class("axis maps", axis_cases())
    t.run_class("live traffic", live_cases())
    t.run_class("signals", signal_cases())
    t.run_class("full disk", disk_cases())
    t.run_class("output paths (links, FIFOs, devices)", path_cases())
    t.run_class("UB probes (logs)", ub_cases())
    print("| class | cases tried | handled well |")
    print("|---|---|---|")
    for name, tried, handled, bad in t.rows:
        print("| %s | %d | %d |" % (name, tried, handled))
    total = sum(r[1] for r in t.rows), sum(r[2] for r in t.rows)
    print("| all | %d | %d |" % total)
    for name, tried, handled, bad in t.rows:
        for b in bad:
            print("not handled well: %s: %s" % (name, b))
    subprocess.run(["rm", "-rf", TMP])
    return 0 if total[0] == total[1] else 1


if __name__ == "__main__":
    sys.exit(main())
