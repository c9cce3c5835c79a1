"""Shared by the module's tests: where the command line and the bundled data are (ctest passes
them in the environment, tests/CMakeLists.txt)."""
import os
import pathlib
import subprocess

import pandas as pd
import pytest

DATA = pathlib.Path(os.environ.get("SHARKSIM_DATA", pathlib.Path(__file__).parents[2] / "data"))
CLI = os.environ.get("SHARKSIM_CLI", "sharksim-cli")


@pytest.fixture
def cli_csv(tmp_path):
    """Runs sharksim-cli with `args` plus --out FILE and reads FILE with pandas."""

    def run(*args):
        out = tmp_path / "out.csv"
        subprocess.run([CLI, *map(str, args), "--out", str(out)], check=True,
                       stderr=subprocess.DEVNULL)
        return pd.read_csv(out, keep_default_na=False, na_values=[""], dtype={"flags": str, "timestamp": str,
                                                                               "station": str})

    return run
