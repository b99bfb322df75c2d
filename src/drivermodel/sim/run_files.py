"""The one reader of a run folder's files, each read safely and checked for its shape.

``sim.run_folder`` writes a run folder; every reader of one (``plotting``, ``view``, the
report) reads it here. Each file goes through :mod:`drivermodel.io`'s safe readers (a regular
file of bounded size: a FIFO or ``/dev/zero`` in its place is refused without blocking), and
what it holds is checked against the run-folder contract: ``summary.json`` a JSON object whose
fields are of their kinds (``run_folder.SUMMARY_FIELDS``), ``geometry.json`` a JSON object with
point lists where the readers expect them, the two Parquet traces with their required columns,
text where text is recorded and numbers or flags everywhere else. A file that fails is an
:class:`~drivermodel.errors.InputError` naming it and what is wrong (one line, exit 2); the
report lists such a run as damaged instead (:func:`run_problem`).
"""

from __future__ import annotations

import io
import math
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple

from drivermodel.errors import InputError
from drivermodel.io import MAX_TABLE_BYTES, check_regular_file, read_bytes, read_json
from drivermodel.sim.run_folder import wrong_field

if TYPE_CHECKING:
    import pandas as pd
    import pyarrow as pa

#: the files of a run folder its readers need (the run-folder contract, docs/outputs.md)
RUN_FILES = ("summary.json", "timeseries.parquet", "foes.parquet", "geometry.json")
#: the columns each trace must have (the ego's time and pose; each foe's, its id and size)
TRACE_COLUMNS = {
    "timeseries.parquet": ("t", "phase", "x", "y", "psi", "speed"),
    "foes.parquet": ("t", "id", "x", "y", "psi", "speed", "length", "width"),
}
#: trace columns that hold text (every other column holds numbers or flags)
TEXT_COLUMNS = frozenset({"phase", "gap_foe", "judged_foe", "id", "movement"})
#: prefixes of trace columns that hold text or flags (the coupled driver's grip states
#: ``grip_r``, ``grip_l``: "gripped", "moving", ..., or a flag, gripped or not)
TEXT_OR_FLAG_PREFIXES = ("grip_",)
#: the geometry's point lists the readers draw: key -> fewest points, whether it is required
GEOMETRY_POINTS = {"reference_path": (2, True), "junction_polygon": (3, False)}


class RunFiles(NamedTuple):
    """What a run folder holds, read and checked."""

    summary: dict[str, Any]
    timeseries: pd.DataFrame
    foes: pd.DataFrame
    geometry: dict[str, Any]


def read_summary(run_dir: str | Path) -> dict[str, Any]:
    """A run's ``summary.json``: a JSON object with a text ``status`` and every field of its
    kind (:func:`~drivermodel.sim.run_folder.wrong_field`)."""
    path = Path(run_dir) / "summary.json"
    summary = read_json(path, "run summary")
    bad = wrong_field(summary)
    if bad is not None:
        field, value, words = bad
        raise InputError(path, field, value, words)
    if not isinstance(summary.get("status"), str):
        raise InputError(path, "status", summary.get("status", "<missing>"), "a run's status")
    return summary


def _points(path: Path, key: str, value: Any, fewest: int) -> None:
    """An :class:`InputError` unless ``value`` is a list of >= ``fewest`` finite [x, y]."""
    ok = isinstance(value, list) and len(value) >= fewest
    if ok:
        for p in value:
            if not (isinstance(p, list) and len(p) == 2):
                ok = False
                break
            if not all(type(v) in (int, float) and math.isfinite(v) for v in p):
                ok = False
                break
    if not ok:
        shown = value if not isinstance(value, list) else f"<{len(value)} items>"
        accepted = f"a list of at least {fewest} points [x, y] in metres, finite numbers"
        raise InputError(path, key, shown, accepted)


def read_geometry(run_dir: str | Path) -> dict[str, Any]:
    """A run's ``geometry.json``: a JSON object with its lanes (id -> points), its conflict
    zones (each an ``id`` and a ``polygon``), its reference path and, if any, its junction
    outline as lists of finite points, and ``path_s`` a list of numbers."""
    path = Path(run_dir) / "geometry.json"
    geometry = read_json(path, "run geometry")
    lanes = geometry.get("lanes")
    if not isinstance(lanes, dict):
        raise InputError(path, "lanes", lanes, "a table of lane id -> points")
    for lane, shape in lanes.items():
        _points(path, f"lanes.{lane}", shape, 2)
    zones = geometry.get("conflict_zones")
    if not isinstance(zones, list):
        raise InputError(path, "conflict_zones", zones, "a list of conflict zones")
    for i, zone in enumerate(zones):
        if not isinstance(zone, dict) or not isinstance(zone.get("id"), str | int):
            raise InputError(path, f"conflict_zones[{i}]", zone, "a table with an id and polygon")
        _points(path, f"conflict_zones[{i}].polygon", zone.get("polygon"), 3)
    for key, (fewest, required) in GEOMETRY_POINTS.items():
        if required or geometry.get(key):
            _points(path, key, geometry.get(key), fewest)
    for key in ("path_s",):
        value = geometry.get(key)
        if value is not None and not (
            isinstance(value, list) and all(type(v) in (int, float) for v in value)
        ):
            raise InputError(path, key, value, "a list of numbers [m]")
    for key in ("stop_line_s", "junction_exit_s"):
        value = geometry.get(key)
        if value is not None and type(value) not in (int, float):
            raise InputError(path, key, value, "a number [m]")
    return geometry


def _check_schema(path: Path, schema: pa.Schema, name: str) -> None:
    """An :class:`InputError` unless the trace ``schema`` has the columns of its file
    (:data:`TRACE_COLUMNS`), text in the text columns and numbers or flags in the others."""
    import pyarrow as pa

    names = schema.names
    missing = [c for c in TRACE_COLUMNS.get(name, ()) if c not in names]
    if missing:
        need = ", ".join(TRACE_COLUMNS[name])
        raise InputError(path, "columns", missing, f"the run-folder contract's columns {need}")
    for fld in schema:
        t = fld.type
        if pa.types.is_null(t):
            continue  # a column never recorded (all missing)
        text = pa.types.is_string(t) or pa.types.is_large_string(t)
        number = pa.types.is_integer(t) or pa.types.is_floating(t) or pa.types.is_boolean(t)
        if fld.name.startswith(TEXT_OR_FLAG_PREFIXES):
            ok, words = text or number, "text or true/false"
        elif fld.name in TEXT_COLUMNS:
            ok, words = text, "text"
        else:
            ok, words = number, "numbers or true/false"
        if not ok:
            raise InputError(path, f"column {fld.name}", str(t), f"a column of {words}")


def check_trace(run_dir: str | Path, name: str) -> None:
    """Check a trace's schema only (its Parquet footer, not its data): a regular file of
    bounded size, readable as Parquet, with the columns of the contract, of their types."""
    import pyarrow.parquet as pq

    path = check_regular_file(Path(run_dir) / name, "run trace", limit=MAX_TABLE_BYTES)
    if path.stat().st_size == 0:
        raise InputError(path, "", None, "a readable run trace in Parquet (the file is empty)")
    try:
        schema = pq.read_schema(path)
    except Exception as err:  # ArrowInvalid, OSError: whatever a damaged file raises
        raise InputError(path, "", None, f"a readable run trace in Parquet ({_why(err)})") from None
    _check_schema(path, schema, name)


def _why(err: Exception) -> str:
    text = str(err).strip()
    return text.splitlines()[0][:120] if text else type(err).__name__


def read_trace(run_dir: str | Path, name: str, columns: list[str] | None = None) -> pd.DataFrame:
    """A run's trace (``timeseries.parquet`` or ``foes.parquet``) as a DataFrame, checked
    (:func:`check_trace`'s rules on what it holds); ``columns``: only those."""
    import pyarrow.parquet as pq

    path = Path(run_dir) / name
    data = read_bytes(path, "run trace", limit=MAX_TABLE_BYTES)
    try:
        schema = pq.read_schema(io.BytesIO(data))  # the footer: every column, checked first
    except Exception as err:  # ArrowInvalid, OSError: an empty, truncated or foreign file
        raise InputError(path, "", None, f"a readable run trace in Parquet ({_why(err)})") from None
    _check_schema(path, schema, name)
    if columns is not None:
        missing = [c for c in columns if c not in schema.names]
        if missing:
            raise InputError(path, "columns", missing, "a run trace with these columns")
    try:
        table = pq.read_table(io.BytesIO(data), columns=columns)  # only those decoded
    except Exception as err:  # a damaged data page behind a good footer
        raise InputError(path, "", None, f"a readable run trace in Parquet ({_why(err)})") from None
    return table.to_pandas()


def read_run(run_dir: str | Path) -> RunFiles:
    """A run folder's summary, traces and geometry, each checked; a time series without one
    sample with an ego pose is refused too (nothing to show)."""
    from drivermodel.metrics.run_metrics import clean_timeseries

    run_dir = Path(run_dir)
    summary = read_summary(run_dir)
    ts = read_trace(run_dir, "timeseries.parquet")
    foes = read_trace(run_dir, "foes.parquet")
    geometry = read_geometry(run_dir)
    if clean_timeseries(ts).empty:
        accepted = "at least one sample with an ego pose (t, x, y, psi, speed)"
        raise InputError(run_dir / "timeseries.parquet", "rows", len(ts), accepted)
    return RunFiles(summary, ts, foes, geometry)


def run_problem(run_dir: str | Path) -> str | None:
    """What is wrong with a finished run's folder, as one line (None if nothing): a missing
    folder or file, a summary or geometry that fails its reader, a trace whose schema does
    (the traces' data are not read: the report's readers skip a run whose data fail)."""
    run_dir = Path(run_dir)
    if not run_dir.is_dir():
        return f"no folder {run_dir}"
    try:
        read_summary(run_dir)
        read_geometry(run_dir)
        for name in TRACE_COLUMNS:
            check_trace(run_dir, name)
    except InputError as err:
        return err.one_line()
    return None
