#!/usr/bin/env python3
"""Baseline for SPEC.md section 11: pandas read_csv + SciPy PchipInterpolator on 1,000,000 fixes.

    env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE /usr/bin/python3 bench/pandas_pchip_baseline.py \
        /tmp/fixes_1m.csv [--runs 5] [--fixes 1000000]

(a) If PATH does not exist, it is generated first (standard library only, so that the C++ benchmark
    can write the same file with its own code):
      * header line ``t,x,y``; then one line per fix; LF line endings, also after the last line;
        no spaces, no quotes; every value printed as C ``"%.3f"`` (Python ``"%.3f" % v``).
      * generator: ``random.Random(42)``; only ``.random()`` and ``.gauss(0, 1)`` are called, in
        this order per fix i = 0 .. N-1 (N = 1,000,000):
            if i > 0:  dt = 1 + 4 * r.random()           (uniform 1-5 s)
                       t  = t + dt
            v       = min(max(v + 0.05 * r.gauss(0, 1), 0.2), 1.2)          (speed, m/s, v0 = 0.5)
            heading = heading + 0.15 * r.gauss(0, 1)                        (rad, heading0 = 0)
            if i > 0:  x = x + v * dt * cos(heading);  y = y + v * dt * sin(heading)
            write "%.3f,%.3f,%.3f\\n" % (t, x, y)
        starting from t = x = y = 0. (t, x, y are double and accumulate unrounded; only the printed
        text is rounded.) A correlated random walk, fixes 0.2-6 m apart, t up to about 3.0e6 s.
        For N = 1,000,000: 1,000,001 lines, 32,507,494 bytes, SHA-256
        cbcd1e9facc419896d0fba2faabd93e6e519718621bb6f8e52a0a27e3e5c27df
        (CPython 3.11.2 and 3.11.7, glibc libm, x86-64).
      Bit-exact reproduction outside Python (checked against this file with an independent
      re-implementation of the following, first 20,000 fixes identical):
        - MT19937 seeded by init_by_array({42}) (CPython seeds a small int through init_by_array
          with the key [42]; NOT std::mt19937(42), which uses init_genrand);
        - random() = ((a >> 5) * 67108864.0 + (b >> 6)) / 9007199254740992.0 for two successive
          32-bit outputs a, b;
        - gauss(0, 1): if a cached value exists, return it and clear the cache; otherwise
          u1 = random(), u2 = random(), g = sqrt(-2 log(1 - u2)), cache sin(2 pi u1) g and
          return cos(2 pi u1) g. (The cache persists across the random() calls for dt.)
        - libm cos, sin, log, sqrt in double; the "%.3f" of glibc printf (round-half-even on the
          exact binary value).
(b) Times, median of --runs runs (after the file is in the page cache, one warm-up read):
      read_csv_s  pandas.read_csv(path) (C engine, default dtypes: float64 columns)
      pchip_s     scipy.interpolate.PchipInterpolator(t, np.column_stack([x, y])) (construction,
                  i.e. Fritsch-Carlson tangents for x(t) and y(t); no evaluation)
      total_s     read_csv + column extraction + PCHIP, timed as one block
    and prints one JSON object {"read_csv_s":..., "pchip_s":..., "total_s":..., ...}.
"""

import argparse
import json
import math
import os
import random
import statistics
import sys
import time

SEED = 42


def generate(path, n):
    r = random.Random(SEED)
    t = x = y = 0.0
    v, heading = 0.5, 0.0
    tmp = path + ".tmp"
    with open(tmp, "w", newline="\n") as fh:
        out = ["t,x,y\n"]
        for i in range(n):
            if i > 0:
                dt = 1.0 + 4.0 * r.random()
                t += dt
            v = min(max(v + 0.05 * r.gauss(0.0, 1.0), 0.2), 1.2)
            heading += 0.15 * r.gauss(0.0, 1.0)
            if i > 0:
                x += v * dt * math.cos(heading)
                y += v * dt * math.sin(heading)
            out.append("%.3f,%.3f,%.3f\n" % (t, x, y))
            if len(out) >= 100000:
                fh.write("".join(out))
                out = []
        fh.write("".join(out))
    os.replace(tmp, path)


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("path")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--fixes", type=int, default=1000000)
    args = ap.parse_args(argv)

    generated_s = None
    if not os.path.exists(args.path):
        t0 = time.perf_counter()
        generate(args.path, args.fixes)
        generated_s = time.perf_counter() - t0

    import numpy as np
    import pandas as pd
    import scipy
    from scipy.interpolate import PchipInterpolator

    pd.read_csv(args.path)           # warm-up: page cache, lazy imports
    reads, pchips, totals = [], [], []
    for _ in range(args.runs):
        t0 = time.perf_counter()
        df = pd.read_csv(args.path)
        t1 = time.perf_counter()
        t = df["t"].to_numpy()
        xy = np.column_stack([df["x"].to_numpy(), df["y"].to_numpy()])
        t2 = time.perf_counter()
        PchipInterpolator(t, xy)
        t3 = time.perf_counter()
        reads.append(t1 - t0)
        pchips.append(t3 - t2)
        totals.append(t3 - t0)
    res = {
        "read_csv_s": round(statistics.median(reads), 4),
        "pchip_s": round(statistics.median(pchips), 4),
        "total_s": round(statistics.median(totals), 4),
        "runs": args.runs,
        "rows": int(len(df)),
        "file_bytes": os.path.getsize(args.path),
        "python": sys.version.split()[0],
        "pandas": pd.__version__,
        "numpy": np.__version__,
        "scipy": scipy.__version__,
    }
    if generated_s is not None:
        res["generated_s"] = round(generated_s, 2)
    print(json.dumps(res))
    return 0


if __name__ == "__main__":
    sys.exit(main())
