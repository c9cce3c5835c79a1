#!/usr/bin/env python3
"""Generate SharkSim's synthetic leopard shark AUV track and its ground truth.

    python3 tools/make_sample_track.py            # writes the two files below
    python3 tools/make_sample_track.py --stats    # also prints a statistics report
    python3 tools/make_sample_track.py --out-dir DIR

Outputs (relative to the repository root unless --out-dir is given):
    data/sample_leopard_shark_auv.csv         the track: header ``t,x,y``, LF line endings
    data/sample_leopard_shark_auv.truth.json  1-based line numbers of every injected anomaly

The data are SYNTHETIC. They imitate what an AUV acoustic tracker records when it follows one
tagged leopard shark (Triakis semifasciata) for about half an hour (SPEC.md section 2): local
metres, fixes 1-2 m and 1-5 s apart at irregular times, imprecise positions (cluster centroids,
2 decimals), no depth column, fixes on top of each other, lost contact - plus the data-quality
problems SharkSim must flag (SPEC.md section 3). Python 3 standard library only; the output is
fully determined by SEED (only random.Random.random() and .gauss() are used, whose sequences are
stable across Python 3 versions), so re-running reproduces the committed files byte for byte.

Model
=====
Simulation clock: integer ticks of DT = 0.1 s from t = 0 (so recorded times are exact at 1 decimal).

True motion: a correlated random walk in the horizontal plane, start at (0, 0), initial heading
HEADING0 (radians, counter-clockwise from +x).
  * Cruising speed v_c: Ornstein-Uhlenbeck process, mean SPEED_MEAN, stationary s.d. SPEED_SD,
    correlation time SPEED_TAU, reflected into [SPEED_MIN, SPEED_MAX] = 0.3-0.8 m/s. With body
    length BODY_LENGTH = 1.0 m that is 0.3-0.8 L/s, leopard-shark cruising (Graham et al. 1990;
    SPEC.md section 3), and speed changes slowly (tens of seconds).
  * Bursts: at the times in BURSTS the speed is raised smoothly toward a peak of about 1 m/s:
    v = v_c + e(t) (v_peak - v_c), e a raised-cosine envelope (ramp BURST_RAMP s up, hold, ramp down).
  * Rests: at the times in RESTS the shark slows smoothly to a stop and lies still on the bottom:
    v = v_c (1 - r(t)), r the same kind of envelope with ramp REST_RAMP s. While v = 0 the position
    is exactly constant.
  * Heading: its rate omega is an Ornstein-Uhlenbeck process, mean 0, stationary s.d. TURN_SD,
    correlation time TURN_TAU (slow meandering). Exact OU discretisation per tick.
  * Hairpin: at HAIRPIN_T the turn rate is overridden by a constant HAIRPIN_SIGN * pi / HAIRPIN_DUR
    for HAIRPIN_DUR s, i.e. a 180 degree reversal (radius about v / omega, under one body length).
  * Position: x += v cos(heading) DT, y += v sin(heading) DT. The instantaneous speed never
    exceeds max(SPEED_MAX, max burst peak) = 1.05 m/s, so the straight-line speed between any two
    consecutive TRUE positions is at most 1.05 m/s (< 1.2 m/s; checked when the script runs).

Tracker (what gets recorded):
  * A fix is emitted once the shark's true position is at least d metres (straight line) from the
    previous fix's true position, d drawn uniformly from [FIX_DIST_MIN, FIX_DIST_MAX] = 1-2 m anew
    after each fix; but never sooner than FIX_DT_MIN = 1 s after the previous fix, and always by
    FIX_DT_MAX = 5 s. This stylises the tracker's ping clustering: fixes 1-2 m and 1-5 s apart,
    irregular in time.
  * Noise: each fix is the true position plus independent Gaussian noise of s.d. NOISE_SD per axis
    (RMS radial error NOISE_SD * sqrt(2), about 0.25 m), then rounded to 2 decimals like a centroid.
  * Coincident fixes: when the shark has not moved since the previous fix (a rest), the tracker
    repeats that fix's centroid exactly: same x, y, later t.
  * Gaps: in each window [start, start + length) of GAPS no fix is recorded (contact lost; the shark
    keeps swimming); the first tick at or after the window's end gives a fix at once.
Total length: the clock runs until DURATION s.

Injected anomalies (after recording; all placed at least 3 rows away from each other, from gaps
and from the hairpin, so every anomaly is isolated and unambiguous):
  * outlier (OUTLIER_AFTER, OUTLIER_OFFSET): the first suitable fix after each given time has its
    position replaced by one OUTLIER_OFFSET metres off the path, perpendicular to the local
    direction of travel (acoustic multipath). "Suitable" = both neighbouring intervals at most
    OUTLIER_MAX_DT = 3 s, so the jump out and back is >= 6 m within 1-3 s, i.e. > 2 m/s.
  * exact_duplicate (EXACT_DUP_AFTER): a copy of the first suitable fix after each given time is
    inserted straight after it (same t, x, y).
  * duplicate_time (DUP_TIME_AFTER): after the first suitable fix after each given time a second row
    is inserted with the same t and a position DUP_TIME_OFFSET metres away (a second centroid).

Anomaly kinds in the truth file (row numbers are 1-based physical line numbers, header = line 1,
first fix = line 2; every row listed is the LATER row of its pair, as Movebank flags "all but the
first"; the pairs themselves are under "details"):
  exact_duplicate  row identical to the row before it (t, x and y)
  duplicate_time   same t as the row before it, different position
  coincident       same x, y as the row before it, different (later) t   (the rests)
  outlier          the multipath fixes
  gap_before       the first fix after each gap
  hairpin          the rows of the reversal: the last fix before the turn starts, every fix during
                   it, and the first fix after it ends
These sets are disjoint. The script recomputes the first three from the written rows (comparing with
the row before, and also with any earlier row) and fails if they differ from what it injected, so
no accidental coincidence can hide among them.
"""

import argparse
import json
import math
import os
import random
import re
import sys

# ---------------------------------------------------------------------------------------------
# Parameters (all units SI: metres, seconds, radians unless stated)
# ---------------------------------------------------------------------------------------------
SEED = 20130601            # random seed (the thesis year)
DT = 0.1                   # simulation tick, s (recorded times are multiples of it)
DURATION = 2100.0          # length of the simulated track, s (35 min)
BODY_LENGTH = 1.0          # shark length, m (the thesis's model); speeds below are in m/s = L/s

SPEED_MEAN = 0.50          # mean cruising speed, m/s
SPEED_SD = 0.12            # stationary s.d. of cruising speed, m/s
SPEED_TAU = 40.0           # correlation time of cruising speed, s
SPEED_MIN = 0.30           # cruising speed reflected into [SPEED_MIN, SPEED_MAX], m/s
SPEED_MAX = 0.80

# bursts: (start s, hold s, peak m/s); ramps of BURST_RAMP s before and after the hold
BURSTS = [(260.0, 12.0, 1.00), (770.0, 15.0, 1.05), (1240.0, 10.0, 0.95), (1720.0, 18.0, 1.00)]
BURST_RAMP = 3.0
# rests: (start s, still s); ramps of REST_RAMP s (slowing down before, speeding up after)
RESTS = [(480.0, 12.0), (1110.0, 16.0), (1880.0, 21.0)]
REST_RAMP = 4.0

HEADING0 = math.radians(30.0)   # initial heading (counter-clockwise from +x)
TURN_SD = math.radians(3.0)     # stationary s.d. of the turn rate, rad/s
TURN_TAU = 10.0                 # correlation time of the turn rate, s

HAIRPIN_T = 640.0          # start of the 180 degree reversal, s
HAIRPIN_DUR = 4.0          # its duration, s (45 deg/s)
HAIRPIN_SIGN = +1          # +1 = counter-clockwise (left), -1 = clockwise

FIX_DIST_MIN = 1.0         # tracker: a fix once the shark is d in [MIN, MAX] m from the last one
FIX_DIST_MAX = 2.0
FIX_DT_MIN = 1.0           # ... but not sooner than this after the last fix, s
FIX_DT_MAX = 5.0           # ... and at the latest this after it, s
NOISE_SD = 0.18            # position noise per axis, m (RMS radial 0.25 m)
DECIMALS = 2               # positions rounded like cluster centroids

GAPS = [(900.0, 60.0), (1400.0, 150.0)]   # (start s, length s) of lost contact

OUTLIER_AFTER = [420.0, 1030.0, 1640.0]   # one outlier at the first suitable fix after each time
OUTLIER_OFFSET = [8.0, 9.5, 7.5]          # their distance off the path, m
OUTLIER_MAX_DT = 3.0                      # both neighbouring intervals at most this, s
EXACT_DUP_AFTER = [200.0, 1180.0, 1790.0]  # exact duplicate row inserted after these fixes
DUP_TIME_AFTER = [350.0, 1300.0, 2000.0]   # same-time second centroid inserted after these fixes
DUP_TIME_OFFSET = [0.6, 1.1, 0.8]          # its distance from the first, m
ISOLATION = 3              # minimum distance, in rows, between any two anomalies

CSV_NAME = "sample_leopard_shark_auv.csv"
TRUTH_NAME = "sample_leopard_shark_auv.truth.json"


# ---------------------------------------------------------------------------------------------
def envelope(t, start, hold, ramp):
    """Raised-cosine bump: 0 before start, rises to 1 over `ramp`, holds `hold`, falls over `ramp`."""
    a, b, c, d = start, start + ramp, start + ramp + hold, start + 2 * ramp + hold
    if t <= a or t >= d:
        return 0.0
    if t < b:
        return 0.5 - 0.5 * math.cos(math.pi * (t - a) / ramp)
    if t <= c:
        return 1.0
    return 0.5 + 0.5 * math.cos(math.pi * (t - c) / ramp)


def reflect(v, lo, hi):
    while v < lo or v > hi:
        v = 2 * lo - v if v < lo else 2 * hi - v
    return v


def centroid(v):
    """Round to DECIMALS like a cluster centroid; +0.0 turns -0.0 into 0.0."""
    return round(v, DECIMALS) + 0.0


def in_gap(t):
    return any(s <= t < s + n for s, n in GAPS)


def simulate(rng):
    """Run the true motion and the tracker. Returns the list of recorded fixes (dicts)."""
    a_v = math.exp(-DT / SPEED_TAU)
    a_w = math.exp(-DT / TURN_TAU)
    ticks = int(round(DURATION / DT))
    min_ticks, max_ticks = int(round(FIX_DT_MIN / DT)), int(round(FIX_DT_MAX / DT))
    x = y = 0.0
    heading = HEADING0
    v_c = SPEED_MEAN
    omega = 0.0
    fixes = []
    vmax_true = 0.0

    def record(tick, was_in_gap):
        if fixes and fixes[-1]["tx"] == x and fixes[-1]["ty"] == y:
            rx, ry, still = fixes[-1]["x"], fixes[-1]["y"], True      # tracker repeats centroid
        else:
            rx = centroid(x + rng.gauss(0.0, NOISE_SD))
            ry = centroid(y + rng.gauss(0.0, NOISE_SD))
            still = False
        fixes.append(dict(tick=tick, t=round(tick * DT, 1), tx=x, ty=y, x=rx, y=ry, heading=heading,
                          still=still, after_gap=was_in_gap, kind=None))
        return FIX_DIST_MIN + (FIX_DIST_MAX - FIX_DIST_MIN) * rng.random()

    target = record(0, False)
    last_tick = 0
    gap_pending = False
    for k in range(1, ticks + 1):
        t = k * DT
        # cruising speed (OU, reflected) and turn rate (OU), exact discretisation
        v_c = reflect(SPEED_MEAN + (v_c - SPEED_MEAN) * a_v
                      + SPEED_SD * math.sqrt(1 - a_v * a_v) * rng.gauss(0.0, 1.0),
                      SPEED_MIN, SPEED_MAX)
        omega = omega * a_w + TURN_SD * math.sqrt(1 - a_w * a_w) * rng.gauss(0.0, 1.0)
        v = v_c
        for start, hold, peak in BURSTS:
            e = envelope(t, start, hold, BURST_RAMP)
            v += e * (peak - v)
        for start, hold in RESTS:
            v *= 1.0 - envelope(t, start, hold, REST_RAMP)
        w = omega
        if HAIRPIN_T <= t < HAIRPIN_T + HAIRPIN_DUR:
            w = HAIRPIN_SIGN * math.pi / HAIRPIN_DUR
        heading += w * DT
        x += v * math.cos(heading) * DT
        y += v * math.sin(heading) * DT
        vmax_true = max(vmax_true, v)

        if in_gap(t):
            gap_pending = True
            continue
        since = k - last_tick
        dist = math.hypot(x - fixes[-1]["tx"], y - fixes[-1]["ty"])
        if gap_pending or (since >= min_ticks and (dist >= target or since >= max_ticks)):
            target = record(k, gap_pending)
            gap_pending = False
            last_tick = k
    return fixes, vmax_true


def pick(fixes, after, taken, ok=lambda i: True):
    """Index of the first fix with t > after that is ISOLATION rows from every index in taken."""
    for i, f in enumerate(fixes):
        if f["t"] <= after or i < 2 or i > len(fixes) - 3:
            continue
        if all(abs(i - j) >= ISOLATION for j in taken) and ok(i):
            return i
    raise RuntimeError("no suitable fix after t=%g" % after)


def inject(fixes, rng):
    """Mark outliers in place and build the final row list with the inserted duplicates."""
    taken = set()
    for i, f in enumerate(fixes):                 # protected rows: gaps, rests, the hairpin
        if f["after_gap"] or f["still"]:
            taken.update({i - 1, i})
    hp_in = [i for i, f in enumerate(fixes) if HAIRPIN_T <= f["t"] <= HAIRPIN_T + HAIRPIN_DUR]
    hairpin = list(range(hp_in[0] - 1, hp_in[-1] + 2)) if hp_in else []
    if not hp_in:                                 # no fix inside the turn: entry and exit only
        nxt = next(i for i, f in enumerate(fixes) if f["t"] > HAIRPIN_T + HAIRPIN_DUR)
        hairpin = [nxt - 1, nxt]
    taken.update(hairpin)

    def short_neighbours(i):
        return (fixes[i]["t"] - fixes[i - 1]["t"] <= OUTLIER_MAX_DT
                and fixes[i + 1]["t"] - fixes[i]["t"] <= OUTLIER_MAX_DT)

    for after, off in zip(OUTLIER_AFTER, OUTLIER_OFFSET):
        i = pick(fixes, after, taken, short_neighbours)
        taken.add(i)
        f = fixes[i]
        dx, dy = fixes[i + 1]["tx"] - fixes[i - 1]["tx"], fixes[i + 1]["ty"] - fixes[i - 1]["ty"]
        n = math.hypot(dx, dy)
        side = 1.0 if rng.random() < 0.5 else -1.0
        f["x"] = centroid(f["tx"] - side * off * dy / n)
        f["y"] = centroid(f["ty"] + side * off * dx / n)
        f["kind"] = "outlier"

    inserts = {}
    for after in EXACT_DUP_AFTER:
        i = pick(fixes, after, taken)
        taken.add(i)
        inserts[i] = dict(fixes[i], kind="exact_duplicate", src=i)
    for after, off in zip(DUP_TIME_AFTER, DUP_TIME_OFFSET):
        i = pick(fixes, after, taken)
        taken.add(i)
        ang = 2 * math.pi * rng.random()
        inserts[i] = dict(fixes[i], kind="duplicate_time", src=i,
                          x=centroid(fixes[i]["x"] + off * math.cos(ang)),
                          y=centroid(fixes[i]["y"] + off * math.sin(ang)))

    rows, line_of = [], {}
    for i, f in enumerate(fixes):
        line_of[i] = len(rows) + 2
        rows.append(f)
        if i in inserts:
            rows.append(inserts[i])
    for r in rows:
        r["line"] = None
    for n, r in enumerate(rows):
        r["line"] = n + 2
    hairpin_lines = [line_of[i] for i in hairpin]
    return rows, line_of, hairpin, hairpin_lines


def fmt(r):
    return "%.1f,%.*f,%.*f" % (r["t"], DECIMALS, r["x"], DECIMALS, r["y"])


def angle_deg(ax, ay, bx, by):
    c = (ax * bx + ay * by) / (math.hypot(ax, ay) * math.hypot(bx, by))
    return math.degrees(math.acos(max(-1.0, min(1.0, c))))


def build():
    rng = random.Random(SEED)
    fixes, vmax_true = simulate(rng)
    rows, line_of, hairpin, hairpin_lines = inject(fixes, rng)
    text = "t,x,y\n" + "".join(fmt(r) + "\n" for r in rows)

    # ---- recompute the duplicate kinds from the written values and compare -------------------
    vals = [tuple(float(v) for v in ln.split(",")) for ln in text.splitlines()[1:]]
    found = {"exact_duplicate": [], "duplicate_time": [], "coincident": []}
    seen_rows, seen_t, seen_xy = set(), set(), set()
    for n, (t, x, y) in enumerate(vals):
        line = n + 2
        if n:
            pt, px, py = vals[n - 1]
            if (t, x, y) == (pt, px, py):
                found["exact_duplicate"].append(line)
            elif t == pt:
                found["duplicate_time"].append(line)
            elif (x, y) == (px, py):
                found["coincident"].append(line)
        # "any earlier row" must find exactly the same rows
        earlier = ((t, x, y) in seen_rows or t in seen_t or (x, y) in seen_xy)
        if earlier != (line in sum(found.values(), [])):
            raise AssertionError("line %d repeats a non-adjacent earlier row" % line)
        seen_rows.add((t, x, y)); seen_t.add(t); seen_xy.add((x, y))
    injected = {k: [r["line"] for r in rows if r["kind"] == k]
                for k in ("exact_duplicate", "duplicate_time")}
    injected["coincident"] = [r["line"] for r in rows if r["still"] and r["kind"] is None]
    for k in found:
        if found[k] != injected[k]:
            raise AssertionError("%s: found %s, injected %s" % (k, found[k], injected[k]))

    truth = {
        "file": CSV_NAME,
        "generator": "tools/make_sample_track.py",
        "seed": SEED,
        "synthetic": True,
        "row_numbering": "1-based physical line numbers; line 1 is the header 't,x,y', the first "
                         "fix is line 2; each duplicate kind lists the later row of its pair",
        "exact_duplicate": injected["exact_duplicate"],
        "duplicate_time": injected["duplicate_time"],
        "coincident": injected["coincident"],
        "outlier": [r["line"] for r in rows if r["kind"] == "outlier"],
        "gap_before": [r["line"] for r in rows if r["after_gap"] and r["kind"] is None],
        "hairpin": hairpin_lines,
        "details": {},
    }
    d = truth["details"]
    d["exact_duplicate_pairs"] = [[line_of[r["src"]], r["line"]] for r in rows
                                  if r["kind"] == "exact_duplicate"]
    d["duplicate_time_pairs"] = [[line_of[r["src"]], r["line"]] for r in rows
                                 if r["kind"] == "duplicate_time"]
    d["coincident_pairs"] = [[r["line"] - 1, r["line"]] for r in rows
                             if r["line"] in injected["coincident"]]
    d["gaps_s"] = [round(rows[ln - 2]["t"] - rows[ln - 3]["t"], 1) for ln in truth["gap_before"]]
    by_line = {r["line"]: r for r in rows}
    d["outlier_jumps_m"] = []
    d["outlier_speeds_m_s"] = []
    for ln in truth["outlier"]:
        p, o, q = by_line[ln - 1], by_line[ln], by_line[ln + 1]
        a = math.hypot(o["x"] - p["x"], o["y"] - p["y"])
        b = math.hypot(q["x"] - o["x"], q["y"] - o["y"])
        d["outlier_jumps_m"].append([round(a, 2), round(b, 2)])
        d["outlier_speeds_m_s"].append([round(a / (o["t"] - p["t"]), 2),
                                        round(b / (q["t"] - o["t"]), 2)])
    h0, h1 = by_line[hairpin_lines[0]], by_line[hairpin_lines[-1]]
    hb, ha = by_line[hairpin_lines[0] - 1], by_line[hairpin_lines[-1] + 1]
    # angle between the step into the first hairpin row and the step out of the last one
    d["hairpin_heading_change_deg"] = round(angle_deg(h0["x"] - hb["x"], h0["y"] - hb["y"],
                                                      ha["x"] - h1["x"], ha["y"] - h1["y"]), 1)
    d["hairpin_true_heading_change_deg"] = round(angle_deg(
        h0["tx"] - hb["tx"], h0["ty"] - hb["ty"], ha["tx"] - h1["tx"], ha["ty"] - h1["ty"]), 1)
    d["max_true_speed_m_s"] = round(vmax_true, 3)
    d["fixes"] = len(rows)
    d["duration_s"] = round(rows[-1]["t"], 1)
    return text, truth, rows, fixes


def stats(rows, fixes, truth):
    """Human-readable statistics of the written track (recorded values) and the true path."""
    def q(v, p):
        s = sorted(v)
        return s[min(len(s) - 1, int(p * (len(s) - 1) + 0.5))]

    def summary(name, v, unit):
        return "%-38s n=%4d min %.3f  p05 %.3f  median %.3f  mean %.3f  p95 %.3f  max %.3f %s" % (
            name, len(v), min(v), q(v, .05), q(v, .5), sum(v) / len(v), q(v, .95), max(v), unit)

    out = ["rows (fixes) %d, duration %.1f s = %.1f min" % (len(rows), rows[-1]["t"],
                                                              rows[-1]["t"] / 60)]
    bad = set(truth["outlier"])
    gap_lines = set(truth["gap_before"])
    dt, step, spd, spd_clean = [], [], [], []
    for a, b in zip(rows, rows[1:]):
        h = b["t"] - a["t"]
        s = math.hypot(b["x"] - a["x"], b["y"] - a["y"])
        if h > 0:
            dt.append(h)
            step.append(s)
            spd.append(s / h)
            if not ({a["line"], b["line"]} & bad) and b["line"] not in gap_lines:
                spd_clean.append(s / h)
    out.append(summary("interval dt>0 (all)", dt, "s"))
    nogap = [h for a, b in zip(rows, rows[1:]) for h in [b["t"] - a["t"]]
             if h > 0 and b["line"] not in gap_lines]
    out.append(summary("interval dt>0 (without the 2 gaps)", nogap, "s"))
    out.append(summary("step length (recorded, dt>0)", step, "m"))
    out.append(summary("speed recorded, all dt>0", spd, "m/s"))
    out.append(summary("speed recorded, w/o outliers & gaps", spd_clean, "m/s"))
    tv = [math.hypot(b["tx"] - a["tx"], b["ty"] - a["ty"]) / (b["t"] - a["t"])
          for a, b in zip(fixes, fixes[1:])]
    out.append(summary("speed between true positions", tv, "m/s"))
    tstep = [math.hypot(b["tx"] - a["tx"], b["ty"] - a["ty"]) for a, b in zip(fixes, fixes[1:])
             if not b["after_gap"]]
    out.append(summary("true step length (w/o gaps)", tstep, "m"))
    err = [math.hypot(f["x"] - f["tx"], f["y"] - f["ty"]) for f in fixes
           if f["kind"] is None and not f["still"]]
    out.append("position error (non-outliers): RMS %.3f m, max %.3f m" % (
        math.sqrt(sum(e * e for e in err) / len(err)), max(err)))
    xs, ys = [r["x"] for r in rows], [r["y"] for r in rows]
    out.append("extent x %.1f..%.1f m, y %.1f..%.1f m" % (min(xs), max(xs), min(ys), max(ys)))
    for k in ("exact_duplicate", "duplicate_time", "coincident", "outlier", "gap_before",
              "hairpin"):
        out.append("%-16s %s" % (k, truth[k]))
    for k, v in truth["details"].items():
        out.append("%-28s %s" % (k, v))
    return "\n".join(out)


def dump_json(obj):
    """json.dumps with indent 2, but each list of numbers (or of number pairs) on one line."""
    text = json.dumps(obj, indent=2)
    text = re.sub(r"\[[\s\d.,\-\[\]]*\]",
                  lambda m: re.sub(r"\s+", "", m.group(0)).replace(",", ", "), text)
    return text + "\n"


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--out-dir", default=os.path.join(here, os.pardir, "data"))
    ap.add_argument("--stats", action="store_true", help="print statistics of the result")
    args = ap.parse_args(argv)

    text, truth, rows, fixes = build()
    # hard requirements of the sample (see the docstring)
    assert 600 <= len(rows) <= 900, len(rows)
    assert 20 * 60 <= rows[-1]["t"] <= 40 * 60
    assert truth["details"]["max_true_speed_m_s"] <= 1.2
    for (a, b), (sa, sb) in zip(truth["details"]["outlier_jumps_m"],
                                truth["details"]["outlier_speeds_m_s"]):
        assert a >= 6 and b >= 6 and sa > 2 and sb > 2, (a, b, sa, sb)

    os.makedirs(args.out_dir, exist_ok=True)
    with open(os.path.join(args.out_dir, CSV_NAME), "w", newline="\n") as fh:
        fh.write(text)
    with open(os.path.join(args.out_dir, TRUTH_NAME), "w", newline="\n") as fh:
        fh.write(dump_json(truth))
    print("wrote %d fixes to %s" % (len(rows), os.path.normpath(os.path.join(args.out_dir,
                                                                               CSV_NAME))))
    if args.stats:
        print(stats(rows, fixes, truth))
    return 0


if __name__ == "__main__":
    sys.exit(main())
