#!/usr/bin/python3
"""Write the SciPy reference fixtures of tests/core/test_time_curve.cpp.

    /usr/bin/python3 tools/make_pchip_fixtures.py               # writes into tests/data/pchip/
    /usr/bin/python3 tools/make_pchip_fixtures.py --out-dir DIR

These files are the independent reference for sharksim::TimeCurve (SPEC.md section 5): the
time curve is SciPy's scipy.interpolate.PchipInterpolator(t, arange(n)), so every number here
comes from SciPy itself, never from our C++ code. Re-running the script gives the same files
(fixed seeds; SciPy 1.10.1, NumPy 1.24.2 on Debian when they were written).

One CSV per knot set, LF line endings, header

    kind,t_s,marker,rate_per_s

then a row `knot` per knot i (t_i, i, SciPy's first derivative at t_i, i.e. its tangent) and a
row `query` per query time (t, PchipInterpolator value, first derivative). Queries are the
exact knots, both ends and random times in between, sorted; all lie inside [t_0, t_{n-1}],
because PCHIP extrapolates outside while our marker clamps. Numbers are Python repr() of the
float64 value (shortest text that reads back to the same double, at most 17 digits).

Knot sets:
    regular_1s      30 knots, 1 s apart
    irregular_auv   50 knots, steps uniform 1-5 s (seed 20130501), like the thesis's AUV fixes
    long_gap        11 knots 1 s apart, a 300 s gap, 11 knots 1 s apart (lost contact)
    three_knots     t = 0, 2, 7.5
    two_knots       t = 10, 12.5 (PCHIP is linear there)
    uneven_ratios   steps of 0.01, 1 and 100 s side by side (ratios 1e-4 .. 1e4); both end
                    tangents hit the rule that sets them to zero
    epoch_seconds   30 knots at Unix time ~1.7e9 s, steps 1-5 s in whole milliseconds
"""

import argparse
import pathlib

import numpy as np
from scipy.interpolate import PchipInterpolator

REPO = pathlib.Path(__file__).resolve().parent.parent
QUERIES = 200  # per file, knots and ends included


def knot_sets():
    rng = np.random.default_rng(20130501)
    auv = 3600.0 + np.concatenate([[0.0], np.cumsum(rng.uniform(1.0, 5.0, 49))])
    gap = np.concatenate([np.arange(11.0), 310.0 + np.arange(11.0)])
    uneven_steps = [100.0, 0.01, 1.0, 100.0, 0.01, 0.01, 100.0, 1.0, 0.01, 1.0, 0.01, 100.0]
    uneven = 50.0 + np.concatenate([[0.0], np.cumsum(uneven_steps)])
    epoch_steps = rng.integers(1000, 5001, 29) / 1000.0
    epoch = 1.7e9 + np.concatenate([[0.0], np.cumsum(epoch_steps)])
    return {
        "regular_1s": np.arange(30.0),
        "irregular_auv": auv,
        "long_gap": gap,
        "three_knots": np.array([0.0, 2.0, 7.5]),
        "two_knots": np.array([10.0, 12.5]),
        "uneven_ratios": uneven,
        "epoch_seconds": epoch,
    }


def query_times(t, rng):
    # A few times just after a knot and just before the next, where the rounding of
    # u = (t - t_i) / h_i matters most, then uniform random times to make up QUERIES.
    near = []
    for a, b in zip(t[:10], t[1:11]):
        near += [a + 1e-9 * (b - a), b - 1e-9 * (b - a)]
    inner = rng.uniform(t[0], t[-1], max(QUERIES - len(t) - len(near), 0))
    q = np.unique(np.concatenate([t, near, inner]))
    return q[(q >= t[0]) & (q <= t[-1])]


def write(path, t):
    assert np.all(np.diff(t) > 0)
    p = PchipInterpolator(t, np.arange(len(t), dtype=float))
    rng = np.random.default_rng(len(t) * 7919 + 1)
    q = query_times(t, rng)
    lines = ["kind,t_s,marker,rate_per_s"]
    for i, (ti, di) in enumerate(zip(t, p(t, 1))):
        lines.append(f"knot,{float(ti)!r},{float(i)!r},{float(di)!r}")
    for qi, vi, di in zip(q, p(q), p(q, 1)):
        lines.append(f"query,{float(qi)!r},{float(vi)!r},{float(di)!r}")
    path.write_text("\n".join(lines) + "\n", encoding="ascii")
    return len(q)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out-dir", type=pathlib.Path, default=REPO / "tests" / "data" / "pchip")
    args = parser.parse_args()
    args.out_dir.mkdir(parents=True, exist_ok=True)
    for name, t in knot_sets().items():
        path = args.out_dir / f"{name}.csv"
        count = write(path, t)
        print(f"{path}: {len(t)} knots, {count} queries, {path.stat().st_size} bytes")


if __name__ == "__main__":
    main()
