"""The Python module against the command line and hand-made inputs (docs/python.md)."""
import threading
import time

import numpy as np
import pandas as pd
import pytest

import sharksim
from conftest import DATA

BUNDLED = [
    ("sample_leopard_shark_auv.csv", {}),
    ("bearded_seal_argos_alaska.csv", {}),
    ("atlantic_storm_tracks_hurdat2.csv", {"preset": "argos-marine-mammal", "vmax": 20}),
]

# The QC CSV's decimals (QcCsv.cpp): the module's numbers must round to the CSV's.
CSV_DECIMALS = {"x_m": 3, "y_m": 3, "z_m": 3, "lon": 7, "lat": 7, "speed_m_s": 4}


def cli_options(options):
    return [a for key, value in options.items() for a in ("--" + key.replace("_", "-"), str(value))]


@pytest.mark.parametrize("name,options", BUNDLED)
def test_qc_equals_the_command_lines_csv_number_for_number(name, options, cli_csv):
    path = DATA / name
    frame = sharksim.qc(path, **options)
    csv = cli_csv("qc", path, "--all-individuals", *cli_options(options))
    assert list(frame.columns) == list(csv.columns)
    assert len(frame) == len(csv) > 0
    assert (frame["individual"].astype(str) == csv["individual"].fillna("").astype(str)).all()
    assert (frame["row"].to_numpy() == csv["row"].to_numpy()).all()
    if frame.attrs["sharksim"]["time_kind"] == "utc":
        expected = pd.to_datetime(csv["timestamp"], utc=True)
        assert (frame["timestamp"] == expected).all()
    else:
        np.testing.assert_allclose(frame["timestamp"], csv["timestamp"].astype(float), rtol=0,
                                   atol=0.5e-3)
    assert (frame["flags"].astype(str) == csv["flags"].fillna("")).all()
    assert (frame["used"].to_numpy() == (csv["used"].to_numpy() == 1)).all()
    decimals = {"t_s": 3, **CSV_DECIMALS}
    for column, places in decimals.items():
        ours, theirs = frame[column].to_numpy(), csv[column].to_numpy(dtype=float)
        assert (np.isnan(ours) == np.isnan(theirs)).all(), column
        both = ~np.isnan(ours)
        # The CSV rounds to `places` decimals; t_s keeps at least 3.
        np.testing.assert_allclose(ours[both], theirs[both], rtol=0, atol=0.5 * 10.0**-places + 1e-12,
                                   err_msg=column)


def test_read_gives_the_files_own_values_as_views_without_copies():
    path = DATA / "sample_leopard_shark_auv.csv"
    raw = pd.read_csv(path)
    frame = sharksim.read(path)
    assert len(frame) == len(raw)
    np.testing.assert_array_equal(frame["time_s"], raw["t"])
    np.testing.assert_array_equal(frame["x_m"], raw["x"])
    np.testing.assert_array_equal(frame["y_m"], raw["y"])
    np.testing.assert_array_equal(frame["row"], np.arange(2, len(raw) + 2))  # header is line 1
    columns = sharksim.read_arrays(path)["individuals"][0]["columns"]
    x = columns["x_m"]
    assert x.base is not None and not x.flags.writeable and not x.flags.owndata
    assert x.strides == (56,)  # a view into the reader's fixes (56 bytes each)


def test_read_of_a_lon_lat_file_has_degrees_and_utc_times():
    frame = sharksim.read(DATA / "bearded_seal_argos_alaska.csv", individual="EB2011_3001")
    raw = pd.read_csv(DATA / "bearded_seal_argos_alaska.csv")
    raw = raw[raw["id"] == "EB2011_3001"]
    assert set(frame["individual"]) == {"EB2011_3001"}
    assert "x_m" not in frame.columns
    np.testing.assert_array_equal(frame["lon"], raw["lon"])
    np.testing.assert_array_equal(frame["lat"], raw["lat"])
    expected = pd.to_datetime(raw["timestamp"], utc=True).reset_index(drop=True)
    assert (frame["timestamp"] == expected).all()


def test_bad_input_raises_read_error_naming_file_line_and_column(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("t,x,y\n0,0,0\n1,abc,0\n")
    with pytest.raises(sharksim.ReadError) as caught:
        sharksim.qc(bad)
    error = caught.value
    assert isinstance(error, ValueError)
    assert error.path == str(bad)
    assert error.line == 3
    assert error.column == "x"
    assert str(bad) + ":3" in str(error)
    with pytest.raises(sharksim.ReadError) as missing:
        sharksim.read(tmp_path / "none.csv")
    assert missing.value.line == 0


def test_options_are_checked_as_the_command_line_checks_them():
    path = DATA / "sample_leopard_shark_auv.csv"
    with pytest.raises(TypeError, match="unexpected option 'vmaxx'"):
        sharksim.qc(path, vmaxx=2)
    with pytest.raises(ValueError, match="vmax: expected a positive number"):
        sharksim.qc(path, vmax=-1)
    with pytest.raises(ValueError, match="speed_filter: expected one of mcconnell, vmask, trip"):
        sharksim.qc(path, speed_filter="fast")
    with pytest.raises(ValueError, match="EB2011_3000"):  # the unknown id's message lists them
        sharksim.qc(DATA / "bearded_seal_argos_alaska.csv", individual="nobody")
    # A lower vmax flags more fixes, as --vmax does.
    assert (~sharksim.qc(path, vmax=0.3)["used"]).sum() > (~sharksim.qc(path)["used"]).sum()


def test_the_gil_is_released_while_the_core_reads(tmp_path):
    big = tmp_path / "walk.csv"
    n = 400_000
    t = np.arange(n, dtype=float)
    pd.DataFrame({"t": t, "x": np.cos(t / 100), "y": np.sin(t / 100)}).to_csv(big, index=False)
    # The compiled call alone (not the DataFrame's pandas work) on another thread, while this
    # one loops. Held, the GIL would stop this loop for the whole call (a thread runs Python
    # only between bytecodes, and the call is one), so its longest pause would be nearly all
    # of it: 0.15 of 0.157 s when tried. Released, the loop runs beside it, pausing only as
    # long as the scheduler makes it.
    worker = threading.Thread(target=sharksim._sharksim.qc_file, args=(str(big), {}))
    start = last = time.perf_counter()
    longest = 0.0
    worker.start()
    while worker.is_alive():
        now = time.perf_counter()
        longest = max(longest, now - last)
        last = now
    elapsed = time.perf_counter() - start
    print(f"longest pause {longest:.4f} s of {elapsed:.3f} s")
    assert elapsed > 0.05
    assert longest < 0.5 * elapsed


def test_an_acoustic_arrays_receivers_are_the_station_column(tmp_path, cli_csv):
    path = tmp_path / "array.csv"
    rows = ["id,timestamp,lon,lat,receiver"]
    for k in range(40):
        receiver = ["VR2-A", "VR2-B", "VR2-C"][k % 3]
        rows.append(f"tag1,2020-01-01T00:{k:02d}:00Z,{-120 + 0.001 * (k % 3):.3f},35.000,{receiver}")
    path.write_text("\n".join(rows) + "\n")
    frame = sharksim.qc(path)
    csv = cli_csv("qc", path, "--all-individuals")
    assert list(frame["station"].astype(str)) == list(csv["station"])
    assert set(frame["station"].cat.categories) == {"VR2-A", "VR2-B", "VR2-C"}
    assert list(frame["flags"].astype(str)) == list(csv["flags"].fillna(""))


@pytest.mark.parametrize("name,options", BUNDLED)
def test_info_is_the_command_lines_json_without_its_process_figures(name, options):
    import json
    import subprocess

    from conftest import CLI
    path = DATA / name
    ours = sharksim.info(path, **options)
    run = subprocess.run([CLI, "info", str(path), "--json", *cli_options(options)], check=True,
                         capture_output=True, text=True)
    theirs = json.loads(run.stdout)
    for key in ("timings_ms", "peak_rss_mb", "loaded_resident_mb", "loaded_bytes_per_fix"):
        assert key in theirs
        del theirs[key]
    assert ours == theirs
    assert len(ours["individuals"]) >= 1
    one = sharksim.info(path, individual=ours["individuals"][-1]["id"], **options)
    assert one["individuals"] == ours["individuals"][-1:]


# The kinematics CSV's decimals (KinematicsCsv.cpp, LocomotionColumns.cpp).
KINEMATICS_DECIMALS = {"marker": 6, "x_m": 4, "y_m": 4, "z_m": 4, "speed_m_s": 4, "speed_bl_s": 4,
                       "heading_deg": 3, "turn_deg": 4, "tail_beat_hz": 4, "tail_amplitude_bl": 4,
                       "tail_lateral_deg": 3, "pitch_deg": 3, "pectoral_alpha_deg": 3,
                       "pectoral_centre_deg": 3, "pectoral_beta_deg": 3, "lon": 7, "lat": 7}


def assert_kinematics_equal(frame, csv):
    assert list(frame.columns) == ["individual"] + list(csv.columns)
    assert len(frame) == len(csv) > 0
    np.testing.assert_allclose(frame["t_s"], csv["t_s"], rtol=0, atol=0.5e-3 + 1e-9)
    assert (frame["vertical"].astype(str) == csv["vertical"]).all()
    assert (frame["illegal"].to_numpy() == (csv["illegal"].to_numpy() == 1)).all()
    if "timestamp" in csv:
        expected = pd.to_datetime(csv["timestamp"], utc=True)
        assert (abs(frame["timestamp"] - expected) <= pd.Timedelta(milliseconds=1)).all()
    for column, places in KINEMATICS_DECIMALS.items():
        if column not in csv:
            continue
        ours, theirs = frame[column].to_numpy(), csv[column].to_numpy(dtype=float)
        assert (np.isnan(ours) == np.isnan(theirs)).all(), column
        both = ~np.isnan(ours)
        np.testing.assert_allclose(ours[both], theirs[both], rtol=0,
                                   atol=0.5 * 10.0**-places + 1e-9, err_msg=column)


@pytest.mark.parametrize("name,options,dt", [
    ("sample_leopard_shark_auv.csv", {}, None),  # the step chosen for the track, 0.2 s
    ("bearded_seal_argos_alaska.csv", {}, 900),
    ("atlantic_storm_tracks_hurdat2.csv", {"preset": "argos-marine-mammal", "vmax": 20}, 1800),
])
def test_kinematics_equals_the_command_lines_csv_number_for_number(name, options, dt, cli_csv):
    path = DATA / name
    last = sharksim.info(path, **options)["individuals"][-1]["id"]
    step = [] if dt is None else ["--dt", dt]
    csv = cli_csv("kinematics", path, "--individual", last, *step, *cli_options(options))
    frame = sharksim.kinematics(path, dt=dt, individual=last, **options)
    assert_kinematics_equal(frame, csv)
    if dt is None:
        assert frame.attrs["dt_s"] == {last: 0.2}
    at_fixes = sharksim.kinematics(path, individual=last, at_fixes=True, **options)
    assert_kinematics_equal(at_fixes, cli_csv("kinematics", path, "--individual", last,
                                              "--at-fixes", *cli_options(options)))
    assert len(at_fixes) == int(sharksim.qc(path, individual=last, **options)["used"].sum())


def test_kinematics_of_every_individual_and_its_options():
    path = DATA / "bearded_seal_argos_alaska.csv"
    every = sharksim.kinematics(path, dt=3600)
    ids = [i["id"] for i in sharksim.info(path)["individuals"]]
    assert set(every["individual"].astype(str)) == set(ids)
    one = sharksim.kinematics(path, dt=3600, individual=ids[0], from_=3600, to=36000)
    assert one["t_s"].iloc[0] == 3600 and one["t_s"].iloc[-1] == 36000 and len(one) == 10
    with pytest.raises(ValueError, match="--to must not be before --from"):
        sharksim.kinematics(path, individual=ids[0], from_=100, to=10)
    with pytest.raises(ValueError, match="spline: expected one of thesis, catmull-rom, centripetal"):
        sharksim.kinematics(path, spline="bezier")
    with pytest.raises(TypeError, match="unexpected option 'dt' \\(it is kinematics\\(\\)'s\\)"):
        sharksim.qc(path, dt=1)
    # The thesis's spline is another path: the module takes the model's options as the CLI does.
    thesis = sharksim.kinematics(path, dt=3600, individual=ids[0], spline="thesis")
    centripetal = sharksim.kinematics(path, dt=3600, individual=ids[0])
    assert not np.allclose(thesis["x_m"], centripetal["x_m"])
