#!/usr/bin/python3
"""Write the SciPy-made .mat fixtures of tests/core/test_mat_reader.cpp.

    /usr/bin/python3 tools/make_mat_fixtures.py               # writes into tests/data/mat/
    /usr/bin/python3 tools/make_mat_fixtures.py --out-dir DIR

The other fixtures of that test are written by matio itself; these two come from an independent
writer (scipy.io.savemat, MAT v5) so that the reader is not only checked against its own library.
The values are literals that are exact in binary or parse identically in C++ and Python, and the
test asserts them with ==, so keep both files in step when editing.

Outputs:
    scipy_struct_v5.mat  struct `track` with fields t, lon, lat, depth (6 fixes, one depth NaN)
    scipy_matrix_v5.mat  5x4 double matrix `track` with columns t, x, y, z (zlib-compressed)
"""

import argparse
import math
import pathlib
import time
from unittest import mock

import numpy as np
import scipy.io

REPO = pathlib.Path(__file__).resolve().parent.parent

STRUCT = {
    "t": [0.0, 60.0, 120.0, 180.0, 240.0, 300.0],
    "lon": [-117.25, -117.2495, -117.249, -117.2485, -117.248, -117.2475],
    "lat": [32.85, 32.8504, 32.8508, 32.8512, 32.8516, 32.852],
    "depth": [1.5, 2.0, math.nan, 3.25, 2.75, 1.0],
}

MATRIX = [
    [0.0, 0.0, 0.0, -1.0],
    [1.5, 1.25, 0.5, -1.5],
    [3.0, 2.5, 1.0, -2.0],
    [4.5, 3.75, 1.5, -2.5],
    [6.0, 5.0, 2.0, -3.0],
]


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out-dir", type=pathlib.Path, default=REPO / "tests" / "data" / "mat")
    args = parser.parse_args()
    args.out_dir.mkdir(parents=True, exist_ok=True)

    # savemat stamps time.asctime() into the 116-byte text header; pin it so that re-running
    # reproduces the committed bytes.
    with mock.patch.object(time, "asctime", return_value="Thu Jan  1 00:00:00 2026"):
        write(args.out_dir)


def write(out_dir: pathlib.Path) -> None:
    # A dict becomes a 1x1 struct; 1-D arrays become 1xN row vectors (oned_as="row").
    track = {name: np.array(values, dtype=np.float64) for name, values in STRUCT.items()}
    scipy.io.savemat(out_dir / "scipy_struct_v5.mat", {"track": track}, format="5")
    scipy.io.savemat(out_dir / "scipy_matrix_v5.mat",
                     {"track": np.array(MATRIX, dtype=np.float64)}, format="5",
                     do_compression=True)


if __name__ == "__main__":
    main()
