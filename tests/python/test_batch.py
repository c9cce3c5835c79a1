"""Batch runs from Python and over Dask against ``sharksim-cli batch`` (docs/batch.md)."""
import shutil
import subprocess

import pandas as pd
import pytest

import sharksim
from conftest import CLI, DATA


@pytest.fixture
def study(tmp_path):
    """A folder of tracks as a study has them: two good files, one bad, one not a track."""
    folder = tmp_path / "tracks"
    folder.mkdir()
    shutil.copy(DATA / "sample_leopard_shark_auv.csv", folder / "shark.csv")
    shutil.copy(DATA / "bearded_seal_argos_alaska.csv", folder / "seals.csv")
    (folder / "broken.csv").write_text("t,x,y\n0,0,0\n1,abc,0\n")
    (folder / "README.txt").write_text("no columns here\n")
    return folder


def cli_batch(folder, out, *args):
    run = subprocess.run([CLI, "batch", str(folder), "--out", str(out), "--quiet", *args],
                         capture_output=True, text=True)
    return run.returncode, run.stderr


def test_batch_finishes_the_rest_reports_the_bad_file_and_equals_the_command_line(study, tmp_path):
    summary = sharksim.batch(study, tmp_path / "py", dt=3600)
    code, stderr = cli_batch(study, tmp_path / "cli", "--dt", "3600")
    assert code == 2  # bad input, after the rest
    assert "broken.csv:3: column 'x': expected a number" in stderr
    ours = (tmp_path / "py" / "summary.csv").read_text()
    theirs = (tmp_path / "cli" / "summary.csv").read_text()
    assert ours == theirs
    assert list(summary["status"]) == ["failed", "failed", "ok", "ok", "ok", "ok"]
    bad = summary.set_index("file").loc[str(study / "broken.csv")]
    assert bad["error"] == f"{study / 'broken.csv'}:3: column 'x': expected a number, found 'abc'"
    assert pd.isna(bad["fixes"])  # unknown, not 0
    readme = summary.set_index("file").loc[str(study / "README.txt")]
    assert "README.txt" in readme["error"]
    ok = summary[summary["status"] == "ok"]
    assert list(ok["individual"].fillna("")) == ["EB2011_3000", "EB2011_3001", "EB2011_3002", ""]
    for _, row in ok.iterrows():
        for column in ("qc_csv", "kinematics_csv"):
            assert (tmp_path / "py" / row[column]).read_bytes() == \
                (tmp_path / "cli" / row[column]).read_bytes()
    # The counts are those of info (one definition of QC for every front end).
    info = sharksim.info(study / "seals.csv")["individuals"][0]
    first = ok.iloc[0]
    assert (first["fixes"], first["used"]) == (info["fixes"], info["used"])
    assert first["flag_speed"] == info["flags"]["speed"]
    assert first["path_length_m"] == pytest.approx(info["path_length_m"], abs=5e-4)
    # A per-individual QC table is the QC CSV of that individual.
    qc = pd.read_csv(tmp_path / "py" / first["qc_csv"])
    assert len(qc) == info["fixes"] and qc["used"].sum() == info["used"]


def test_batch_options_are_the_command_lines(study, tmp_path):
    with pytest.raises(TypeError, match="batch runs every individual"):
        sharksim.batch(study, tmp_path / "x", individual="EB2011_3000")
    quick = sharksim.batch(study / "shark.csv", tmp_path / "qc_only", kinematics=False, vmax=0.3)
    assert list(quick["kinematics_csv"].fillna("")) == [""]
    assert quick["used"].iloc[0] < sharksim.batch(study / "shark.csv", tmp_path / "all")["used"].iloc[0]


def test_dask_on_a_two_worker_local_cluster_gives_the_summary_batch_gives(study, tmp_path):
    import distributed  # scripts/setup.sh installs Debian's python3-distributed

    import sharksim.dask

    local = sharksim.batch(study, tmp_path / "local", dt=3600)
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True,
                                  dashboard_address=None) as cluster, \
            distributed.Client(cluster) as client:
        assert len(client.scheduler_info()["workers"]) == 2
        spread = sharksim.dask.batch(study, tmp_path / "cluster", client=client, dt=3600)
    pd.testing.assert_frame_equal(local, spread)
    assert (tmp_path / "local" / "summary.csv").read_text() == \
        (tmp_path / "cluster" / "summary.csv").read_text()
    for name in spread["kinematics_csv"].dropna():
        assert (tmp_path / "local" / name).read_bytes() == (tmp_path / "cluster" / name).read_bytes()
