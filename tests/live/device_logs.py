#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""A session written as device logs by this script, from docs/formats.md ("Device logs") alone,
is imported and calibrated (issue 11, done-when 1).

The script is its own rig and sky, sharing nothing with StarCal but the documented formats and
the bundled catalogue's data (resources/catalog/bsc5.csv):
  - the truth: gyro and accelerometer biases, star-sensor installation angles
    (C_m_s = Rz(az) Rx(ax) Ry(ay), active elementary rotations), an initial attitude and a plan of
    holds and body-axis rotations;
  - the IMU: exact increments of that motion on the rotating Earth (WGS-84 normal gravity),
    biases and white noise, written as a KF-GINS text file (7 columns, no header, GPS seconds of
    week, body axes forward-right-down: the axis map), read with no options;
  - the sky: geometric star directions (no aberration, no refraction; scenario device.star_vectors
    "geometric") from the catalogue's ICRS places, proper motion, parallax, frame bias, IAU 2006
    precession, the leading IAU 1980 nutation terms, the Earth rotation angle and GAST;
  - the star tracker: every catalogue star of the 10x10 deg field above 10 deg elevation, 1" noise
    per axis, plus 2 false spots per frame, none identified (catalogue code 0), shuffled;
  - clock pairs: the device clock against TAI every second.
Then `starcal-cli import` writes a recording, `starcal-cli replay` and `starcal-cli calibrate`
run it, and the test checks: every eps, nabla and alpha within 3 sigma of the truth, verdict
PASS, replay == calibrate, at least 99 % of the true stars identified and no more identified
than there were true stars.
With --attitude the tracker is one that outputs attitude (docs/formats.md, "Attitude records"): each
second its C_c_s against the GCRS (the script's own sky model), with an error of 1", 1" and 8" (about the
boresight) drawn from the covariance it writes, in its own axes (x forward, y right, z down against
StarCal's sensor frame: the axis map --star-axes frd). Checked: the same, with at least 99 % of the
attitude records used instead of the identification counts.
With --attitude --no-axis-maps (issue 22, item 3) the same attitude logs are read without their axis maps
(--imu-axes rfu over the KF-GINS layout's implied frd, no --star-axes frd): a consistent mis-mapping that the data
cannot show. Checked: `calibrate` ends FAIL (exit 5) naming the axis maps (alignment_tilt_far: the alignment finds
the IMU upside down against the scenario's stated level attitude).
usage: device_logs.py BINARY_DIR SOURCE_DIR [--keep DIR] [--table] [--attitude [--no-axis-maps]]
"""
import calendar
import csv
import json
import math
import os
import random
import subprocess
import sys
import tempfile

BIN = os.path.join(sys.argv[1], "app", "starcal-cli")
SRC = sys.argv[2]
KEEP = sys.argv[sys.argv.index("--keep") + 1] if "--keep" in sys.argv else None
TABLE = "--table" in sys.argv
ATTITUDE = "--attitude" in sys.argv
NO_AXIS_MAPS = "--no-axis-maps" in sys.argv

AS = math.pi / 180 / 3600
DEG = math.pi / 180
rng = random.Random(20261217)

# ---------------------------------------------------------------- small linear algebra
def mat(r):
    return [list(x) for x in r]


def mm(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def mv(a, v):
    return [a[0][0] * v[0] + a[0][1] * v[1] + a[0][2] * v[2], a[1][0] * v[0] + a[1][1] * v[1] + a[1][2] * v[2],
            a[2][0] * v[0] + a[2][1] * v[1] + a[2][2] * v[2]]


def tr(a):
    return [[a[j][i] for j in range(3)] for i in range(3)]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def norm(v):
    n = math.sqrt(dot(v, v))
    return [x / n for x in v]


def rot_axis(a, ang):
    """Active rotation by ang about unit axis a (Rodrigues)."""
    c, s = math.cos(ang), math.sin(ang)
    x, y, z = a
    C = 1 - c
    return [[c + x * x * C, x * y * C - z * s, x * z * C + y * s], [y * x * C + z * s, c + y * y * C, y * z * C - x * s],
            [z * x * C - y * s, z * y * C + x * s, c + z * z * C]]


def Rx(a):
    return rot_axis([1, 0, 0], a)


def Ry(a):
    return rot_axis([0, 1, 0], a)


def Rz(a):
    return rot_axis([0, 0, 1], a)


# passive rotations (astronomy convention): R1, R2, R3
def P1(a):
    c, s = math.cos(a), math.sin(a)
    return [[1, 0, 0], [0, c, s], [0, -s, c]]


def P2(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, 0, -s], [0, 1, 0], [s, 0, c]]


def P3(a):
    c, s = math.cos(a), math.sin(a)
    return [[c, s, 0], [-s, c, 0], [0, 0, 1]]


# ---------------------------------------------------------------- the rig
SITE = (108.9 * DEG, 34.2 * DEG, 400.0)  # lon, lat, h
EPOCH = (2025, 6, 15, 14, 0, 0)
EPOCH_ISO = "2025-06-15T14:00:00Z"
TAI_MINUS_UTC = 37.0
RATE = 100.0
DT = 1.0 / RATE
GPS_SOW0 = 356000.0  # device clock (KF-GINS style: GPS seconds of week) at t = 0
TRUTH = {
    "eps_deg_h": [0.012, -0.008, 0.010],
    "nabla_ug": [40.0, -55.0, 30.0],
    "alpha_arcsec": [420.0, -380.0, 900.0],
}
ARW = 0.005 * DEG / 60.0  # rad/sqrt(s)  (0.005 deg/sqrt(h))
VRW = 10e-6 * 9.80665  # m/s/sqrt(s)   (10 ug/sqrt(Hz))
STAR_SIGMA = 1.0 * AS
INIT = (0.4, -0.3, 25.0)  # pitch, roll, yaw deg
PLAN = [("hold", 150.0)]
for axis, ang in [("x", 45), ("x", -90), ("x", 45), ("y", 45), ("y", -90), ("y", 45), ("z", 90), ("x", 40), ("x", -40),
                  ("z", 90), ("y", 40), ("y", -40)]:
    PLAN += [("rotate", axis, 10.0 if ang > 0 else -10.0, abs(ang) / 10.0), ("hold", 60.0)]

WIE = 7.2921151467e-5
lon, lat, hgt = SITE
w_ie_n = [0.0, WIE * math.cos(lat), WIE * math.sin(lat)]


def normal_gravity(lat, h):
    # WGS-84 (NIMA TR8350.2): Somigliana, then the second-order height correction.
    a, f, GM, e2 = 6378137.0, 1 / 298.257223563, 3.986004418e14, 6.69437999014e-3
    s2 = math.sin(lat) ** 2
    g0 = 9.7803253359 * (1 + 0.00193185265241 * s2) / math.sqrt(1 - e2 * s2)
    m = WIE ** 2 * a ** 2 * (a * (1 - f)) / GM
    return g0 * (1 - 2 / a * (1 + f + m - 2 * f * s2) * h + 3 * h * h / a ** 2)


G = normal_gravity(lat, hgt)
C_n_m0 = mm(mm(Rz(INIT[2] * DEG), Rx(INIT[0] * DEG)), Ry(INIT[1] * DEG))
al = [x * AS for x in TRUTH["alpha_arcsec"]]
C_m_s = mm(mm(Rz(al[2]), Rx(al[0])), Ry(al[1]))
AXES = {"x": [1, 0, 0], "y": [0, 1, 0], "z": [0, 0, 1]}

# segments with absolute times: (t0, t1, axis or None, rate rad/s, C_n_m at t0)
segs = []
t = 0.0
C = C_n_m0
for s in PLAN:
    if s[0] == "hold":
        segs.append((t, t + s[1], None, 0.0, C))
        t += s[1]
    else:
        _, ax, rate, dur = s
        segs.append((t, t + dur, AXES[ax], rate * DEG, C))
        C = mm(C, rot_axis(AXES[ax], rate * DEG * dur))
        t += dur
T_END = t


def attitude(tt):
    for (t0, t1, ax, rate, C0) in segs:
        if tt <= t1 or (t0, t1) == segs[-1][:2]:
            if ax is None:
                return C0, [0.0, 0.0, 0.0]
            return mm(C0, rot_axis(ax, rate * (min(tt, t1) - t0))), [rate * x for x in ax] if tt < t1 else [0.0, 0.0, 0.0]
    raise ValueError


# ---------------------------------------------------------------- IMU log (KF-GINS, FRD axes)
def imu_rates(tt):
    C, w_nm_m = attitude(tt)
    C_m_n = tr(C)
    w = [a + b for a, b in zip(w_nm_m, mv(C_m_n, w_ie_n))]
    f = mv(C_m_n, [0.0, 0.0, G])
    return w, f


def write_imu(path):
    eps = [x * DEG / 3600 for x in TRUTH["eps_deg_h"]]
    nab = [x * 1e-6 * 9.80665 for x in TRUTH["nabla_ug"]]
    n = int(round(T_END * RATE))
    lines = []
    prev = imu_rates(0.0)
    for k in range(1, n + 1):
        t1 = k * DT
        # Simpson over the interval, with the rate segments split at their ends (exact for
        # piecewise-constant body rates up to the slowly turning Earth rate).
        t0 = t1 - DT
        mid = imu_rates(t0 + DT / 2)
        end = imu_rates(t1 - 1e-12)
        start = imu_rates(t0 + 1e-12)
        dth = [(a + 4 * b + c) * DT / 6 for a, b, c in zip(start[0], mid[0], end[0])]
        dv = [(a + 4 * b + c) * DT / 6 for a, b, c in zip(start[1], mid[1], end[1])]
        # a turn that starts or ends inside the interval: integrate its two parts exactly
        for (s0, s1, ax, rate, _) in segs:
            if ax is not None:
                for edge in (s0, s1):
                    if t0 < edge < t1:
                        pa, pb = edge - t0, t1 - edge
                        wa, fa = imu_rates(t0 + pa / 2)
                        wb, fb = imu_rates(edge + pb / 2)
                        dth = [x * pa + y * pb for x, y in zip(wa, wb)]
                        dv = [x * pa + y * pb for x, y in zip(fa, fb)]
        dth = [x + e * DT + rng.gauss(0, ARW * math.sqrt(DT)) for x, e in zip(dth, eps)]
        dv = [x + b * DT + rng.gauss(0, VRW * math.sqrt(DT)) for x, b in zip(dv, nab)]
        # device axes forward-right-down: dev = (m_y, m_x, -m_z)
        d1 = [dth[1], dth[0], -dth[2]]
        d2 = [dv[1], dv[0], -dv[2]]
        lines.append("%.3f %.12e %.12e %.12e %.12e %.12e %.12e\n" % (GPS_SOW0 + t1, *d1, *d2))
    with open(path, "w") as fh:
        fh.writelines(lines)
    return n


# ---------------------------------------------------------------- sky (geometric places)
def jd_utc(sec_after_epoch):
    y, mo, d, h, mi, s = EPOCH
    unix = calendar.timegm((y, mo, d, h, mi, s)) + sec_after_epoch
    return 2440587.5 + unix / 86400.0


def fund_nutation(T):
    D = (297.85036 + 445267.111480 * T - 0.0019142 * T * T + T ** 3 / 189474) * DEG
    M = (357.52772 + 35999.050340 * T - 0.0001603 * T * T - T ** 3 / 300000) * DEG
    Mp = (134.96298 + 477198.867398 * T + 0.0086972 * T * T + T ** 3 / 56250) * DEG
    F = (93.27191 + 483202.017538 * T - 0.0036825 * T * T + T ** 3 / 327270) * DEG
    Om = (125.04452 - 1934.136261 * T + 0.0020708 * T * T + T ** 3 / 450000) * DEG
    return D, M, Mp, F, Om


# (D, M, M', F, Omega, dpsi, dpsi_T, deps, deps_T) in 0.0001"
NUT = [(0, 0, 0, 0, 1, -171996, -174.2, 92025, 8.9), (-2, 0, 0, 2, 2, -13187, -1.6, 5736, -3.1),
       (0, 0, 0, 2, 2, -2274, -0.2, 977, -0.5), (0, 0, 0, 0, 2, 2062, 0.2, -895, 0.5), (0, 1, 0, 0, 0, 1426, -3.4, 54, -0.1),
       (0, 0, 1, 0, 0, 712, 0.1, -7, 0), (-2, 1, 0, 2, 2, -517, 1.2, 224, -0.6), (0, 0, 0, 2, 1, -386, -0.4, 200, 0),
       (0, 0, 1, 2, 2, -301, 0, 129, -0.1), (-2, -1, 0, 2, 2, 217, -0.5, -95, 0.3), (-2, 0, 1, 0, 0, -158, 0, 0, 0),
       (-2, 0, 0, 2, 1, 129, 0.1, -70, 0), (0, 0, -1, 2, 2, 123, 0, -53, 0), (2, 0, 0, 0, 0, 63, 0, 0, 0),
       (0, 0, 1, 0, 1, 63, 0.1, -33, 0), (2, 0, -1, 2, 2, -59, 0, 26, 0), (0, 0, -1, 0, 1, -58, -0.1, 32, 0),
       (0, 0, 1, 2, 1, -51, 0, 27, 0)]


def sky_model(sec):
    """NPB (ICRS -> true equator and equinox of date) and GAST at sec after the epoch."""
    jdu = jd_utc(sec)
    jdtt = jdu + (TAI_MINUS_UTC + 32.184) / 86400
    T = (jdtt - 2451545.0) / 36525
    # frame bias
    B = mm(mm(P1(-(-6.8192e-3 * AS)), P2(-16.617e-3 * AS)), P3(-14.6e-3 * AS))
    zeta = (2.650545 + 2306.083227 * T + 0.2988499 * T * T + 0.01801828 * T ** 3) * AS
    z = (-2.650545 + 2306.077181 * T + 1.0927348 * T * T + 0.01826837 * T ** 3) * AS
    theta = (2004.191903 * T - 0.4294934 * T * T - 0.04182264 * T ** 3) * AS
    P = mm(mm(P3(-z), P2(theta)), P3(-zeta))
    eps0 = (84381.406 - 46.836769 * T - 0.0001831 * T * T + 0.00200340 * T ** 3) * AS
    D, M, Mp, F, Om = fund_nutation(T)
    dpsi = deps = 0.0
    for (a, b, c, d, e, s0, s1, c0, c1) in NUT:
        arg = a * D + b * M + c * Mp + d * F + e * Om
        dpsi += (s0 + s1 * T) * math.sin(arg)
        deps += (c0 + c1 * T) * math.cos(arg)
    dpsi *= 1e-4 * AS
    deps *= 1e-4 * AS
    N = mm(mm(P1(-(eps0 + deps)), P3(-dpsi)), P1(eps0))
    NPB = mm(N, mm(P, B))
    Du = jdu - 2451545.0  # UT1 = UTC
    era = 2 * math.pi * ((0.7790572732640 + 1.00273781191135448 * Du) % 1.0)
    gmst = era + (0.014506 + 4612.156534 * T + 1.3915817 * T * T - 0.00000044 * T ** 3) * AS
    gast = gmst + dpsi * math.cos(eps0) + (0.00264096 * math.sin(Om) + 0.00006352 * math.sin(2 * Om)) * AS
    return NPB, gast


def earth_bary_au(sec):
    d = jd_utc(sec) - 2451545.0
    g = (357.528 + 0.9856003 * d) * DEG
    L = (280.460 + 0.9856474 * d) * DEG
    lam = L + (1.915 * math.sin(g) + 0.020 * math.sin(2 * g)) * DEG
    R = 1.00014 - 0.01671 * math.cos(g) - 0.00014 * math.cos(2 * g)
    e = (23.439 - 4e-7 * d) * DEG
    sun = [R * math.cos(lam), R * math.cos(e) * math.sin(lam), R * math.sin(e) * math.sin(lam)]
    return [-x for x in sun]


def load_catalogue():
    stars = []
    with open(os.path.join(SRC, "resources", "catalog", "bsc5.csv")) as fh:
        rows = [r for r in fh if not r.lstrip().startswith("#")]
    for r in csv.DictReader(rows):
        if float(r["vmag"]) > 6.5:
            continue
        ra, dec = float(r["ra_deg"]) * DEG, float(r["dec_deg"]) * DEG
        yrs = (jd_utc(T_END / 2) - 2451545.0) / 365.25
        pmra = float(r["pmra_mas_yr"] or 0) * 1e-3 * AS / math.cos(dec)
        pmdec = float(r["pmdec_mas_yr"] or 0) * 1e-3 * AS
        plx = max(0.0, float(r["parallax_mas"] or 0)) * 1e-3 * AS
        ra += pmra * yrs
        dec += pmdec * yrs
        u = [math.cos(dec) * math.cos(ra), math.cos(dec) * math.sin(ra), math.sin(dec)]
        stars.append((r["id"], float(r["vmag"]), u, plx))
    return stars


NEAREST = {}


def c_n_e():
    """ECEF to the site's ENU frame n."""
    E = [-math.sin(lon), math.cos(lon), 0.0]
    Nn = [-math.sin(lat) * math.cos(lon), -math.sin(lat) * math.sin(lon), math.cos(lat)]
    U = [math.cos(lat) * math.cos(lon), math.cos(lat) * math.sin(lon), math.sin(lat)]
    return [E, Nn, U]


def write_stars(path):
    stars = load_catalogue()
    # nearest neighbour of every star (for "resolvable": no other catalogue star within 60")
    bydec = sorted(range(len(stars)), key=lambda i: stars[i][2][2])
    for a in range(len(bydec)):
        ua = stars[bydec[a]][2]
        for b in range(a + 1, len(bydec)):
            ub = stars[bydec[b]][2]
            if ub[2] - ua[2] > 1e-3:
                break
            d = math.acos(min(1.0, dot(ua, ub)))
            for k in (bydec[a], bydec[b]):
                NEAREST[stars[k][0]] = min(NEAREST.get(stars[k][0], 1.0), d)
    for st_ in stars:
        NEAREST.setdefault(st_[0], 1.0)
    NPB, _ = sky_model(T_END / 2)  # precession-nutation moves < 2 mas over the session
    eb = earth_bary_au(T_END / 2)
    tod = []
    for (sid, vmag, u, plx) in stars:
        p = norm([u[i] - plx * eb[i] for i in range(3)])
        tod.append((sid, vmag, mv(NPB, p)))
    C_n_e = c_n_e()
    half = math.tan(5 * DEG)
    lines = ["# written by tests/live/device_logs.py: unidentified spots, 1\" noise, 2 false spots per frame\n",
             "t[s] code id u_x u_y u_z sigma[arcsec] mag\n"]
    nframes = nstars = nfalse = 0
    resolvable = [0]
    cache_t, cache, cache_bore = -1e9, [], [0.0, 0.0, 1.0]
    _, gast0 = sky_model(0.0)
    for k in range(1, int(T_END) + 1):
        tt = float(k) + 0.5  # mid-exposure, half a second after the whole second
        if tt > T_END - 1:
            break
        gast = gast0 + WIE * tt  # the Earth's rate over the session (1.00273781 x 2 pi / day)
        C_n_tod = mm(C_n_e, P3(gast))
        C, _ = attitude(tt)
        C_n_s = mm(C, C_m_s)
        C_s_n = tr(C_n_s)
        bore_tod = mv(tr(C_n_tod), [C_n_s[0][2], C_n_s[1][2], C_n_s[2][2]])
        if abs(tt - cache_t) > 20 or dot(bore_tod, cache_bore) < math.cos(1 * DEG):
            cache_t, cache_bore = tt, bore_tod
            cache = [s for s in tod if dot(s[2], bore_tod) > math.cos(12 * DEG)]
        spots = []
        infield = []
        for (sid, vmag, v) in cache:
            r_n = mv(C_n_tod, v)
            if r_n[2] < math.sin(10 * DEG):
                continue
            r_s = mv(C_s_n, r_n)
            if r_s[2] <= 0 or abs(r_s[0] / r_s[2]) > half or abs(r_s[1] / r_s[2]) > half:
                continue
            infield.append([sid, vmag, r_s])
        # Stars closer than 30" are one spot (the sensor does not resolve them): the flux-weighted
        # centroid, with the combined magnitude.
        merged = []
        for st_ in sorted(infield, key=lambda x: x[1]):
            for m in merged:
                if dot(m[2], st_[2]) > math.cos(30 * AS):
                    fa, fb = 10 ** (-0.4 * m[1]), 10 ** (-0.4 * st_[1])
                    m[2] = norm([(fa * a + fb * b) for a, b in zip(m[2], st_[2])])
                    m[1] = -2.5 * math.log10(fa + fb)
                    m[3] = False
                    break
            else:
                merged.append([st_[0], st_[1], st_[2], True])
        for (sid, vmag, r_s, single) in merged:
            if single and NEAREST[sid] > 60 * AS:
                resolvable[0] += 1
            e1 = norm(cross(r_s, [1, 0, 0]))
            e2 = cross(r_s, e1)
            a, b = rng.gauss(0, STAR_SIGMA), rng.gauss(0, STAR_SIGMA)
            u = norm([r_s[i] + a * e1[i] + b * e2[i] for i in range(3)])
            spots.append((u, vmag + rng.gauss(0, 0.2)))
            nstars += 1
        for _ in range(2):
            x, y = rng.uniform(-half, half), rng.uniform(-half, half)
            spots.append((norm([x, y, 1.0]), rng.uniform(3.0, 7.0)))
            nfalse += 1
        rng.shuffle(spots)
        for (u, mg) in spots:
            lines.append("%.6f 0 0 %.15f %.15f %.15f 1.0 %.2f\n" % (GPS_SOW0 + tt, u[0], u[1], u[2], mg))
        nframes += 1
    with open(path, "w") as fh:
        fh.writelines(lines)
    return nframes, nstars, nfalse, resolvable[0]


def dcm_to_quat(C):
    """Scalar-first Hamilton quaternion of a rotation matrix (v_a = C v_b), Shepperd's method."""
    tr_ = C[0][0] + C[1][1] + C[2][2]
    cands = [tr_, C[0][0], C[1][1], C[2][2]]
    k = max(range(4), key=lambda i: cands[i])
    if k == 0:
        w = math.sqrt(1 + tr_) / 2
        q = [w, (C[2][1] - C[1][2]) / (4 * w), (C[0][2] - C[2][0]) / (4 * w), (C[1][0] - C[0][1]) / (4 * w)]
    elif k == 1:
        x = math.sqrt(1 + 2 * C[0][0] - tr_) / 2
        q = [(C[2][1] - C[1][2]) / (4 * x), x, (C[0][1] + C[1][0]) / (4 * x), (C[0][2] + C[2][0]) / (4 * x)]
    elif k == 2:
        y = math.sqrt(1 + 2 * C[1][1] - tr_) / 2
        q = [(C[0][2] - C[2][0]) / (4 * y), (C[0][1] + C[1][0]) / (4 * y), y, (C[1][2] + C[2][1]) / (4 * y)]
    else:
        z = math.sqrt(1 + 2 * C[2][2] - tr_) / 2
        q = [(C[1][0] - C[0][1]) / (4 * z), (C[0][2] + C[2][0]) / (4 * z), (C[1][2] + C[2][1]) / (4 * z), z]
    return q if q[0] >= 0 else [-x for x in q]


ATT_SIGMA = [1.0 * AS, 1.0 * AS, 8.0 * AS]  # the tracker's attitude error in s: cross-boresight, about it
A_S_DEV = [[0, 1, 0], [1, 0, 0], [0, 0, -1]]  # v_s = A v_dev: the tracker's x forward, y right, z down (frd)


def write_attitudes(path):
    """An attitude-output tracker: C_c_s (c = GCRS) per second, in the tracker's own axes."""
    NPB, _ = sky_model(T_END / 2)
    C_n_e = c_n_e()
    _, gast0 = sky_model(0.0)
    cov_s = [[ATT_SIGMA[i] ** 2 if i == j else 0.0 for j in range(3)] for i in range(3)]
    cov_dev = mm(mm(tr(A_S_DEV), cov_s), A_S_DEV)  # e_s = A e_dev
    lines = ["# written by tests/live/device_logs.py --attitude: C_c_s of an attitude-output tracker, c = GCRS\n",
             "t[s] q_w q_x q_y q_z c_xx[arcsec2] c_xy[arcsec2] c_xz[arcsec2] c_yy[arcsec2] c_yz[arcsec2] "
             "c_zz[arcsec2] frame stars\n"]
    n = 0
    for k in range(1, int(T_END) + 1):
        tt = float(k) + 0.5
        if tt > T_END - 1:
            break
        gast = gast0 + WIE * tt
        C_n_tod = mm(C_n_e, P3(gast))
        C, _ = attitude(tt)
        C_n_s = mm(C, C_m_s)
        C_gcrs_n = mm(tr(NPB), tr(C_n_tod))  # v_tod = NPB v_gcrs, r_n = C_n_tod v_tod
        C_c_s = mm(C_gcrs_n, C_n_s)
        # measured C_s_c = Exp([e x]) C_s_c(true), so C_c_s(meas) = C_c_s(true) Exp(-[e x])
        e = [rng.gauss(0, ATT_SIGMA[i]) for i in range(3)]
        ang = math.sqrt(sum(x * x for x in e))
        C_meas = mm(C_c_s, rot_axis([x / ang for x in e], -ang)) if ang > 0 else C_c_s
        q = dcm_to_quat(mm(C_meas, A_S_DEV))  # C_c_dev = C_c_s C_s_dev
        c = [cov_dev[0][0], cov_dev[0][1], cov_dev[0][2], cov_dev[1][1], cov_dev[1][2], cov_dev[2][2]]
        lines.append("%.6f %.12f %.12f %.12f %.12f " % (GPS_SOW0 + tt, q[0], q[1], q[2], q[3]) +
                     " ".join("%.6g" % (x / AS ** 2) for x in c) + " gcrs 12\n")
        n += 1
    with open(path, "w") as fh:
        fh.writelines(lines)
    return n


def write_sync(path):
    y, mo, d, h, mi, s = EPOCH
    tai0 = calendar.timegm((y, mo, d, h, mi, s)) + TAI_MINUS_UTC  # TAI s since 1970 TAI
    lines = ["device[s] tai[s] accuracy[ns]\n"]
    for k in range(0, int(T_END) + 1):
        lines.append("%.3f %.3f 50\n" % (GPS_SOW0 + k, tai0 + k))
    with open(path, "w") as fh:
        fh.writelines(lines)


def scenario():
    def plan_json():
        segs_j = []
        for s in PLAN:
            if s[0] == "hold":
                segs_j.append({"type": "hold", "duration_s": s[1]})
            else:
                segs_j.append({"type": "rotate", "axis": s[1], "rate_deg_s": s[2], "duration_s": s[3]})
        return {"schema_version": 1, "initial_attitude_deg": list(INIT), "segments": segs_j}
    return {"schema_version": 1, "name": "device-logs", "preset": "sky-wide",
            "site": {"lon_deg": 108.9, "lat_deg": 34.2, "height_m": 400}, "epoch_utc": EPOCH_ISO,
            "imu": {"rate_hz": 100, "gyro_bias_deg_h": 0.01, "arw_deg_sqrt_h": 0.005, "accel_bias_ug": 50,
                    "vrw_ug_sqrt_hz": 10},
            "star_sensor": {"mode": "catalog", "catalog": "bundled", "field_deg": [10, 10], "rate_hz": 1,
                            "installation_error_arcmin": [10, 10, 20], "noise_arcsec_3sigma": 3, "stars_per_frame": 50},
            "device": {"star_vectors": "geometric"}, "plan": plan_json()}


def main():
    d = KEEP or tempfile.mkdtemp(prefix="starcal-logs-")
    os.makedirs(d, exist_ok=True)
    imu, st, sy, sc = (os.path.join(d, n) for n in ("imu.txt", "stars.txt", "sync.txt", "scenario.json"))
    n_imu = write_imu(imu)
    if ATTITUDE:
        natt = write_attitudes(st)
        print(f"wrote {n_imu} IMU samples and {natt} attitude records in {d}")
    else:
        nframes, nstars, nfalse, nres = write_stars(st)
        print(f"wrote {n_imu} IMU samples, {nframes} star frames with {nstars} star spots ({nres} resolvable stars) "
              f"and {nfalse} false spots in {d}")
    write_sync(sy)
    json.dump(scenario(), open(sc, "w"), indent=1)
    rec = os.path.join(d, "session.scr")
    if os.path.exists(rec):
        os.remove(rec)
    if NO_AXIS_MAPS:
        # The IMU's frd and the tracker's frd both read as StarCal's own axes.
        bare = ["--imu", imu, "--stars", st, "--sync", sy, "--scenario", sc, "--imu-axes", "rfu"]
        out = os.path.join(d, "calibrate-no-maps.json")
        r = subprocess.run([BIN, "calibrate"] + bare + ["--json", out, "--quiet"], capture_output=True, text=True)
        print(r.stdout)
        if r.returncode not in (0, 5):
            raise SystemExit(f"calibrate failed ({r.returncode}): {r.stderr[-3000:]}")
        j = json.load(open(out))
        codes = {x["code"]: x for x in j["verdict"]["reasons"]}
        al = j.get("alignment") or {}
        print("alignment:", al.get("text"))
        for k in ("alpha_x", "alpha_y", "alpha_z"):
            f = j["final"][k]
            v = TRUTH["alpha_arcsec"]["xyz".index(k[-1])]
            print(f"{k}: estimate {f['estimate']:.1f} truth {v:.1f} error {f['estimate'] - v:.1f} sigma {f['sigma']:.2f}")
        fails = []
        if r.returncode != 5 or j["verdict"]["status"] != "FAIL":
            fails.append(f"exit {r.returncode}, verdict {j['verdict']['status']} (expected FAIL, exit 5)")
        if "alignment_tilt_far" not in codes or codes["alignment_tilt_far"]["severity"] != "fail":
            fails.append(f"no fail reason alignment_tilt_far: {j['verdict']['reasons']}")
        elif "axis maps" not in codes["alignment_tilt_far"]["message"]:
            fails.append(f"alignment_tilt_far does not name the axis maps: {codes['alignment_tilt_far']['message']}")
        if fails:
            print("FAIL:\n  " + "\n  ".join(fails))
            sys.exit(1)
        print("PASS: " + codes["alignment_tilt_far"]["message"])
        return
    common = ["--imu", imu, "--stars", st, "--sync", sy, "--scenario", sc] + (["--star-axes", "frd"] if ATTITUDE else [])
    r = subprocess.run([BIN, "import"] + common + ["--out", rec], capture_output=True, text=True)
    if r.returncode != 0:
        raise SystemExit(f"import failed ({r.returncode}): {r.stderr}")
    print(r.stderr.strip())
    rep, cal = os.path.join(d, "replay.json"), os.path.join(d, "calibrate.json")
    # The uncertainty budget once, with a small Monte Carlo check (tst_uncertainty_budget tests it).
    r1 = subprocess.run([BIN, "replay", rec, "--json", rep, "--quiet", "--no-budget"], capture_output=True, text=True)
    # (Not in the sanitizer stage, STARCAL_TEST_NO_BUDGET=1: there its twin runs take over 5 min.)
    budget = ["--no-budget"] if os.environ.get("STARCAL_TEST_NO_BUDGET") == "1" else ["--budget-runs", "10"]
    r2 = subprocess.run([BIN, "calibrate"] + common + ["--json", cal] + budget, capture_output=True, text=True)
    print(r2.stdout)
    fails = []
    for name, rr in (("replay", r1), ("calibrate", r2)):
        if rr.returncode not in (0, 5):
            raise SystemExit(f"{name} failed ({rr.returncode}): {rr.stderr[-3000:]}")
    a, b = json.load(open(rep)), json.load(open(cal))
    truth = {"eps_x": TRUTH["eps_deg_h"][0], "eps_y": TRUTH["eps_deg_h"][1], "eps_z": TRUTH["eps_deg_h"][2],
             "nabla_x": TRUTH["nabla_ug"][0], "nabla_y": TRUTH["nabla_ug"][1], "nabla_z": TRUTH["nabla_ug"][2],
             "alpha_x": TRUTH["alpha_arcsec"][0], "alpha_y": TRUTH["alpha_arcsec"][1], "alpha_z": TRUTH["alpha_arcsec"][2]}
    rows = []
    for k, v in truth.items():
        fe, fr = b["final"][k], a["final"][k]
        if fe["estimate"] != fr["estimate"] or fe["sigma"] != fr["sigma"]:
            fails.append(f"{k}: calibrate {fe['estimate']} != replay {fr['estimate']}")
        err = fe["estimate"] - v
        rows.append((k, v, fe["estimate"], err, fe["sigma"], err / fe["sigma"], fe["unit"]))
        if abs(err) > 3 * fe["sigma"]:
            fails.append(f"{k}: error {err:.4g} {fe['unit']} = {err / fe['sigma']:.2f} sigma")
    for k, v, e, err, s, ns, u in rows:
        print(f"{k:8s} truth {v:10.4f} estimate {e:10.4f} error {err:9.4f} sigma {s:8.4f} ({ns:+.2f} sigma) {u}")
    if TABLE:
        print("| state | truth | estimate | error | sigma | error/sigma |\n|---|---:|---:|---:|---:|---:|")
        for k, v, e, err, s, ns, u in rows:
            print(f"| {k} ({u}) | {v:.4g} | {e:.4f} | {err:.4f} | {s:.4f} | {ns:+.2f} |")
    for name, j in (("replay", a), ("calibrate", b)):
        if j["verdict"]["status"] != "PASS":
            fails.append(f"{name}: verdict {j['verdict']['status']}: {j['verdict']['reasons']}")
    if ATTITUDE:
        au = b.get("attitude_updates") or {}
        print("attitude updates:", json.dumps(au))
        if au.get("used", 0) < 0.99 * natt:
            fails.append(f"attitude updates: {au} of {natt} records (< 99 % used)")
        if b["alignment"].get("method") != "stars":
            fails.append(f"alignment: {b['alignment']}")
        if fails:
            print("FAIL:\n  " + "\n  ".join(fails))
            sys.exit(1)
        print("PASS")
        return
    ident = b.get("identification") or {}
    print("identification:", json.dumps(ident))
    print(f"identified {ident.get('identified', 0)} spots: {100.0 * ident.get('identified', 0) / nres:.2f} % of the {nres} "
          f"resolvable stars, {nstars} star spots")
    if ident.get("identified", 0) < 0.99 * nres:
        fails.append(f"identified {ident.get('identified')} of {nres} resolvable stars (< 99 %)")
    if ident.get("identified", 0) > nstars:
        fails.append(f"identified {ident.get('identified')} spots but only {nstars} were stars: false spots identified")
    if b["alignment"].get("method") != "stars":
        fails.append(f"alignment: {b['alignment']}")
    if fails:
        print("FAIL:\n  " + "\n  ".join(fails))
        sys.exit(1)
    print("PASS")


main()
