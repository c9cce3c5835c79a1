"""SharkSim from Python: tracks read, geo-referenced and quality-controlled by the same core as
the desktop application and ``sharksim-cli``, as pandas DataFrames.

    import sharksim
    fixes = sharksim.read("track.csv")            # every individual's fixes as read
    qc = sharksim.qc("track.csv", vmax=2.5)       # the QC table, as ``sharksim-cli qc`` writes it
    summary = sharksim.info("track.csv")          # as ``sharksim-cli info --json``
    kin = sharksim.kinematics("track.csv", dt=1)  # as ``sharksim-cli kinematics --dt 1``

Options are named as the command line's (docs/python.md): individual, skip_bad_rows, up_axis,
origin=(lat, lon), preset, vmax, speed_filter, detection_range, false_detection_window, gap,
body_length; ``kinematics`` also takes the model's (spline, handle_scale, min_fraction, timing,
harmonics) and the sampling's (dt, from_, to, at_fixes). Bad input raises ``sharksim.ReadError`` (a ValueError) with ``path``, ``line``,
``column`` and ``detail``.
"""

import io
import json
import os
import tempfile

import numpy as np
import pandas as pd

from . import _sharksim
from ._sharksim import ReadError

__version__ = _sharksim.__version__
__all__ = ["read", "read_arrays", "qc", "kinematics", "info", "batch", "ReadError"]


def read_arrays(path, **options):
    """The fixes of every individual as numpy arrays, without copies: read-only views into the
    reader's own memory, kept alive by the arrays. Returns the file's description (path, format,
    coordinates, time_kind, skipped_rows) with ``individuals``, a list of
    ``{"id": ..., "columns": {...}}``, the columns of ``read``.
    """
    return _sharksim.read_file(str(path), options)


def _frame(individuals, first_columns):
    frames = []
    for individual in individuals:
        columns = individual["columns"]
        n = len(columns["row"])
        data = {"individual": np.full(n, individual["id"], dtype=object)}
        data.update(columns)
        frames.append(pd.DataFrame(data, columns=first_columns + [c for c in columns if c not in first_columns]))
    if not frames:
        return pd.DataFrame(columns=first_columns)
    return pd.concat(frames, ignore_index=True) if len(frames) > 1 else frames[0]


def read(path, **options):
    """Every individual's fixes as read, one row each, in file order: individual, row (the
    file's line), time_s (seconds since 1970 for date-times, else as in the file), timestamp
    (UTC, for date-time files), then lon and lat for lon/lat files or x_m and y_m for local
    ones, z_m (up, metres; a depth d is z = -d), and station (acoustic arrays). A lon/lat
    file's metres are the QC table's (``qc``), geo-referenced per individual."""
    result = read_arrays(path, **options)
    frame = _frame(result["individuals"], ["individual", "row", "time_s"])
    if result["time_kind"] == "utc":
        frame.insert(3, "timestamp", pd.to_datetime(frame["time_s"], unit="s", utc=True))
    frame.attrs["sharksim"] = {k: v for k, v in result.items() if k != "individuals"}
    return frame


def _timestamps(time_s, time_kind, decimals):
    """The QC CSV's timestamp column: UTC date-times as datetime64 (to the microsecond: the
    CSV's at most 6 decimals), seconds as the file's numbers."""
    if time_kind != "utc":
        return time_s
    micro = np.round(time_s * 1e6)
    finite = np.isfinite(micro)
    ns = np.where(finite, micro, 0).astype("int64") * 1000
    stamps = pd.to_datetime(ns, utc=True)
    return stamps.where(finite, pd.NaT)


def _texts(codes, text_of):
    """A categorical column from integer codes, each distinct code's text computed once."""
    values, inverse = np.unique(codes, return_inverse=True)
    return pd.Categorical.from_codes(inverse, categories=[text_of(int(v)) for v in values])


def qc(path, **options):
    """The QC table of every individual (or of ``individual=``), with the columns, names and
    units of ``sharksim-cli qc --all-individuals``: individual, row, timestamp, t_s, x_m, y_m,
    z_m, lon, lat, speed_m_s, flags, used, station. Numbers at full precision (the CSV rounds
    them); missing values are NaN. timestamp is datetime64 (UTC) for date-time files and the
    file's seconds otherwise, as ``pd.read_csv(..., parse_dates=["timestamp"])`` reads the CSV;
    flags is categorical with the CSV's texts ("speed;gap_before", "" for none); used is a
    bool. Warnings are in ``frame.attrs["warnings"]``."""
    result = _sharksim.qc_file(str(path), options)
    frames = []
    for individual in result["individuals"]:
        c = individual["columns"]
        n = len(c["row"])
        stations = (pd.Categorical.from_codes(c["station_codes"], categories=c["station_names"])
                    if "station_codes" in c else np.full(n, np.nan))
        frames.append(pd.DataFrame({
            "individual": pd.Categorical.from_codes(np.zeros(n, dtype=np.int8),
                                                    categories=[individual["id"]]),
            "row": c["row"],
            "timestamp": _timestamps(c["time_s"], result["time_kind"], result["time_decimals"]),
            "t_s": c["t_s"], "x_m": c["x_m"], "y_m": c["y_m"], "z_m": c["z_m"],
            "lon": c["lon"], "lat": c["lat"], "speed_m_s": c["speed_m_s"],
            "flags": _texts(c["flag_bits"], _sharksim.flag_names),
            "used": c["used"],
            "station": stations,
        }))
    if not frames:
        frame = pd.DataFrame(columns=["individual", "row", "timestamp", "t_s", "x_m", "y_m", "z_m",
                                      "lon", "lat", "speed_m_s", "flags", "used", "station"])
    elif len(frames) == 1:
        frame = frames[0]
    else:
        # Categories differ by individual; concat unions them.
        frame = pd.concat(frames, ignore_index=True)
        for column in ("individual", "flags", "station"):
            if frame[column].dtype == object and any(
                    isinstance(f[column].dtype, pd.CategoricalDtype) for f in frames):
                frame[column] = frame[column].astype("category")
    frame.attrs["sharksim"] = {k: v for k, v in result.items() if k != "individuals"}
    frame.attrs["warnings"] = {i["id"]: i["warnings"] for i in result["individuals"]}
    return frame


def kinematics(path, dt=None, **options):
    """The kinematics table of every individual (or of ``individual=``), with the columns,
    names and units of ``sharksim-cli kinematics`` after a first column, individual: t_s,
    marker, x_m, y_m, z_m, speed_m_s, speed_bl_s, heading_deg, turn_deg, vertical, illegal, the
    locomotion columns (tail_beat_hz .. pectoral_beta_deg), then timestamp (date-time files) and
    lon, lat (lon/lat files). Numbers at full precision (the CSV rounds them); vertical is
    categorical (rising, holding, sinking), illegal a bool. ``dt`` (s) is the step, chosen per
    individual as the command line chooses it when left out (``frame.attrs["dt_s"]``);
    ``from_``, ``to`` (s since the individual's first fix) bound it and ``at_fixes=True``
    samples at the used fixes instead."""
    if dt is not None:
        options["dt"] = dt
    result = _sharksim.kinematics_file(str(path), options)
    frames = []
    names = []
    for individual in result["individuals"]:
        c = individual["columns"]
        names = c["header"]  # the CSV's columns, in its order (one file: the same for all)
        n = len(c["t_s"])
        data = {"individual": pd.Categorical.from_codes(np.zeros(n, dtype=np.int8),
                                                        categories=[individual["id"]])}
        for name in names:
            if name == "vertical":
                data[name] = pd.Categorical.from_codes(c["vertical_codes"],
                                                       categories=c["vertical_names"])
            elif name == "timestamp":
                data[name] = _timestamps(c["time_s"], "utc", result["time_decimals"])
            else:
                data[name] = c[name]
        frames.append(pd.DataFrame(data, columns=["individual"] + names))
    if not frames:
        frame = pd.DataFrame(columns=["individual"] + names)
    elif len(frames) == 1:
        frame = frames[0]
    else:
        frame = pd.concat(frames, ignore_index=True)
        frame["individual"] = frame["individual"].astype("category")
        frame["vertical"] = pd.Categorical(frame["vertical"],
                                           categories=frames[0]["vertical"].cat.categories)
    frame.attrs["sharksim"] = {k: v for k, v in result.items() if k != "individuals"}
    frame.attrs["dt_s"] = {i["id"]: i["dt_s"] for i in result["individuals"]}
    return frame


def info(path, **options):
    """What ``sharksim-cli info --json`` says of the file and of every individual (or of
    ``individual=``), as a dict: file, format, coordinates, time, has_depth, fixes,
    skipped_rows, warnings and individuals (id, fixes, used, start, end, duration_s,
    raw_length_m, path_length_m, median_interval_s, median_step_m, gap_threshold_s, flags, qc,
    stations, warnings). The command's timings_ms, peak_rss_mb and loaded_* describe its own
    process and are left out."""
    return json.loads(_sharksim.info_file(str(path), options))


# summary.csv's text columns: read as text even when every value looks like a number or is empty.
_SUMMARY_TEXT = {c: str for c in ("file", "individual", "status", "error", "warnings", "qc_csv",
                                  "kinematics_csv")}


def _summary_frame(text):
    frame = pd.read_csv(io.StringIO(text), keep_default_na=False, na_values=[""],
                        dtype=_SUMMARY_TEXT)
    # Counts stay integers; a file that could not be read has none (<NA>, not 0).
    for column in frame.columns:
        if column in ("fixes", "used") or column.startswith("flag_"):
            frame[column] = frame[column].astype("Int64")
    return frame


def _write_atomically(path, text):
    """Writes `text` to `path` whole or not at all, as the command line's AtomicFile does."""
    directory = os.path.dirname(os.path.abspath(path))
    handle, temporary = tempfile.mkstemp(dir=directory, prefix=".summary.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w", encoding="utf-8", newline="") as out:
            out.write(text)
            out.flush()
            os.fsync(out.fileno())
        os.replace(temporary, path)
    except BaseException:
        os.unlink(temporary)
        raise


def _batch_plan(files_or_dirs, out):
    """The inputs (directories expanded as the command line expands them) and their output
    names, and the output directory made."""
    if isinstance(files_or_dirs, (str, os.PathLike)):
        files_or_dirs = [files_or_dirs]
    inputs = _sharksim.batch_inputs([str(p) for p in files_or_dirs])
    os.makedirs(out, exist_ok=True)
    return inputs, _sharksim.output_bases(inputs)


def _finish_batch(out, row_texts):
    text = _sharksim.batch_summary_header() + "".join(row_texts)
    _write_atomically(os.path.join(out, "summary.csv"), text)
    return _summary_frame(text)


def batch(files_or_dirs, out, jobs=0, **options):
    """``sharksim-cli batch`` in this process: QC and kinematics of every individual of the
    files (and of the directories' .csv, .tsv, .txt and .mat files) on ``jobs`` threads (0: one
    per core), each individual's ``<name>.qc.csv`` and ``<name>.kinematics.csv`` written to
    ``out``, and ``out/summary.csv``, which is returned as a DataFrame (one row per individual,
    and one per file that could not be read, with status "failed" and the reader's message).
    Options: those of ``kinematics`` without ``individual``, and ``kinematics=False`` for the QC
    tables alone (docs/batch.md)."""
    inputs, bases = _batch_plan(files_or_dirs, out)
    return _finish_batch(out, [_sharksim.batch_files(inputs, bases, options, str(out), jobs)])
