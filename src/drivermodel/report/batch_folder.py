"""What the report reads of a batch folder, checked: the summary table and its label axes, the
batch file's thresholds, and which finished runs' folders are missing or damaged.

Every run id the table holds is a plain name and its ``run_dir`` a folder inside the batch
folder's ``runs/`` (:func:`drivermodel.sim.run_folder.check_run_id`), checked when the table is
read; the report's readers find a run's folder by :func:`run_folder`, which checks again."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from drivermodel.errors import InputError
from drivermodel.io import read_parquet, read_toml
from drivermodel.metrics.outcome import control_lost
from drivermodel.metrics.thresholds import SafetyThresholds, thresholds_from
from drivermodel.sim.run_files import run_problem
from drivermodel.sim.run_folder import (
    DAMAGED,
    KIND_WORDS,
    LABEL_FIELDS,
    RUN_ID_RE,
    RUN_ID_RULE,
    RUNS_DIR,
    batch_run_dir,
    check_run_id,
    field_kind,
    is_kind,
)

#: the statuses of a run that finished (the runs counted in the rates and measures)
FINISHED = ("ok", "collision")


def finished_runs(df: pd.DataFrame) -> pd.DataFrame:
    """The rows of a summary table whose run finished (status "ok" or "collision")."""
    return df[df["status"].isin(FINISHED)]


def lost_control(df: pd.DataFrame) -> pd.Series:
    """Per row of a summary table, whether the run lost the car (``control_lost``,
    :mod:`drivermodel.metrics.control`); False where the table has no such value."""
    if "control_lost" not in df.columns:
        return pd.Series(False, index=df.index)
    return df["control_lost"].map(lambda v: control_lost({"control_lost": v})).astype(bool)


def risk_runs(df: pd.DataFrame) -> pd.DataFrame:
    """The finished runs that kept the car: those the report's rates, measures, paired
    comparisons and distributions are computed over. A run that lost control (out of its
    lane, off the road, its arm's QP infeasible) is counted apart: what followed the loss is
    the model's failure to drive, not the phenotype's risk."""
    done = finished_runs(df)
    return done[~lost_control(done)]


def batch_thresholds(batch_dir: Path) -> tuple[SafetyThresholds, str | None]:
    """The batch file's ``[report.thresholds]`` over the defaults, and the file if it has them."""
    file = batch_dir / "batch.toml"
    if not file.exists():
        return SafetyThresholds(), None
    data = read_toml(file, "batch file (the copy drivermodel batch keeps in its folder)")
    report = data.get("report") or {}
    over = report.get("thresholds") if isinstance(report, dict) else None
    return thresholds_from(over, file), str(file) if over else None


def resolve_thresholds(
    batch_dir: Path, overrides: dict[str, object] | None = None
) -> SafetyThresholds:
    """The batch file's ``[report.thresholds]`` (from ``batch.toml`` in the batch folder), then
    ``overrides`` (the report command's ``--threshold``) on top."""
    base, _ = batch_thresholds(batch_dir)
    return thresholds_from(overrides, None, "--threshold ", base)


def read_batch_folder(batch_dir: Path) -> tuple[pd.DataFrame, list[str]]:
    """The summary table and the label axes of a batch folder; an :class:`InputError` naming
    the damaged file (and how to rebuild the summary) if one cannot be read."""
    table = batch_dir / "summary.parquet"
    if not batch_dir.is_dir():
        raise InputError(batch_dir, "", None, "a batch folder written by drivermodel batch")
    if not table.is_file():
        accepted = "a batch folder written by drivermodel batch"
        raise InputError(batch_dir, "summary.parquet", str(table), accepted)
    rebuild = f"rebuild it from the run folders: drivermodel report --rebuild {batch_dir}"
    try:
        df = read_parquet(table, "summary table")
    except InputError as err:  # empty, truncated, not Parquet, too large
        raise InputError(table, "", None, f"{err.accepted}; {rebuild}") from None
    missing = [c for c in ("run_id", "status") if c not in df.columns]
    if missing:
        raise InputError(table, "", None, f"a summary table with columns {missing} ({rebuild})")
    if df.empty:
        raise InputError(table, "rows", 0, f"a summary table with at least one run ({rebuild})")
    _check_run_ids(table, df, rebuild)
    axes: list[str] = []
    if (batch_dir / "plan.json").exists():
        from drivermodel.batch.store import read_plan

        axes = list(dict.fromkeys(k for e in read_plan(batch_dir) for k in e["labels"]))
    _check_kinds(table, df, axes, rebuild)
    return df, axes


def _check_kinds(table: Path, df: pd.DataFrame, axes: list[str], rebuild: str) -> None:
    """Every boolean and number column of a run's summary fields holds booleans or numbers
    (or nothing): ``collision_sumo = "no"`` is not read as true. Label columns (the batch's
    axes, the driver's descriptions) are the batch's, not checked."""
    for col in df.columns:
        kind = field_kind(str(col))
        if kind not in ("bool", "int", "number") or col in axes or col in LABEL_FIELDS:
            continue
        values = df[col]
        if kind == "bool" and values.dtype == bool:
            continue
        numeric = pd.api.types.is_numeric_dtype(values) and values.dtype != bool
        if kind != "bool" and numeric:
            continue
        for rid, v in zip(df["run_id"], values, strict=True):
            missing = v is None or v is pd.NA or (isinstance(v, float | np.floating) and v != v)
            if not missing and not is_kind(v, kind):
                words = KIND_WORDS[kind] if kind != "int" else "a number"
                raise InputError(table, f"{col} (run {rid})", v, f"{words}; {rebuild}")


def _check_run_ids(table: Path, df: pd.DataFrame, rebuild: str) -> None:
    """Every run id of the summary table a plain name, every ``run_dir`` a run folder
    ``runs/<plain name>`` (:func:`~drivermodel.sim.run_folder.check_run_id`): no row names a
    path outside the batch folder."""
    twice = df["run_id"][df["run_id"].duplicated()]
    if len(twice):
        rid = twice.iloc[0]
        rows = [i + 1 for i, r in enumerate(df["run_id"]) if r == rid]
        accepted = f"one row per run (rows {rows} are all run {rid!r}); {rebuild}"
        raise InputError(table, "run_id", rid, accepted)
    dirs = df["run_dir"] if "run_dir" in df.columns else pd.Series(None, index=df.index)
    for i, (rid, rel) in enumerate(zip(df["run_id"], dirs, strict=True)):
        try:
            check_run_id(rid, table, f"run_id (row {i + 1})")
            run_folder(Path(), rid, rel, table)
        except InputError as err:
            raise InputError(table, err.field, err.value, f"{err.accepted}; {rebuild}") from None


def run_folder(batch_dir: Path, run_id: Any, run_dir: Any = None, file: Any = None) -> Path:
    """The folder of a run of a summary table: its ``run_dir`` (``runs/<name>``), else
    ``runs/<run_id>``; an :class:`InputError` if either names anything but a folder inside the
    batch folder's ``runs/``. Every reader of the report finds a run's folder here."""
    if not isinstance(run_dir, str):  # None or NaN: the run's own folder
        return batch_run_dir(batch_dir, run_id, file)
    head, _, name = run_dir.partition("/")
    if head != RUNS_DIR or not RUN_ID_RE.fullmatch(name):
        source = file if file is not None else batch_dir
        accepted = f"{RUNS_DIR}/<name>, a run folder inside the batch folder ({RUN_ID_RULE})"
        raise InputError(source, f"run_dir (run {run_id})", run_dir, accepted)
    return batch_dir / RUNS_DIR / name


def damaged_runs(batch_dir: Path, df: pd.DataFrame) -> dict[str, str]:
    """run_id -> the problem of each finished run whose folder is missing or has a file that
    fails its reader (:func:`drivermodel.sim.run_files.run_problem`: the summary and geometry
    are read and checked, the traces' Parquet schemas; their data are not), and of each run
    the batch store recorded as "damaged" (a value of the wrong kind in its ``summary.json``)."""
    out: dict[str, str] = {}
    for _, row in df[df["status"] == DAMAGED].iterrows():  # its summary.json, as the store saw
        out[str(row["run_id"])] = str(row.get("message") or "summary.json damaged")
    for _, row in finished_runs(df).iterrows():
        rid = str(row["run_id"])
        d = run_folder(batch_dir, rid, row.get("run_dir"))
        rel = d.relative_to(batch_dir).as_posix()
        if not d.is_dir():
            out[rid] = f"no folder {rel}"
            continue
        problem = run_problem(d)
        if problem is not None:
            out[rid] = problem.replace(str(d), rel)
    return out
