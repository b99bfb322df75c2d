"""What the report reads of a batch folder, checked: the summary table and its label axes, the
batch file's thresholds, and which finished runs' folders are missing or damaged."""

from __future__ import annotations

from pathlib import Path

import pandas as pd

from drivermodel.errors import InputError
from drivermodel.io import read_toml
from drivermodel.metrics.outcome import control_lost
from drivermodel.metrics.thresholds import SafetyThresholds, thresholds_from
from drivermodel.view.data import RUN_FILES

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
        df = pd.read_parquet(table)
    except Exception as err:  # ArrowInvalid, OSError, ...: whatever a damaged file raises
        why = str(err).splitlines()[0][:120] if str(err) else type(err).__name__
        raise InputError(table, "", None, f"a readable summary table ({why}); {rebuild}") from None
    missing = [c for c in ("run_id", "status") if c not in df.columns]
    if missing:
        raise InputError(table, "", None, f"a summary table with columns {missing} ({rebuild})")
    axes: list[str] = []
    if (batch_dir / "plan.json").exists():
        from drivermodel.batch.store import read_plan

        axes = list(dict.fromkeys(k for e in read_plan(batch_dir) for k in e["labels"]))
    return df, axes


def damaged_runs(batch_dir: Path, df: pd.DataFrame) -> dict[str, str]:
    """run_id -> the problem of each finished run whose folder is missing or has a file that
    cannot be read (parquet footers and JSON are read; the data are not)."""
    import json

    import pyarrow.parquet as pq

    out: dict[str, str] = {}
    for _, row in finished_runs(df).iterrows():
        rid = str(row["run_id"])
        rel = row.get("run_dir") if isinstance(row.get("run_dir"), str) else f"runs/{rid}"
        d = batch_dir / rel
        if not d.is_dir():
            out[rid] = f"no folder {rel}"
            continue
        for name in RUN_FILES:
            f = d / name
            try:
                if name.endswith(".parquet"):
                    pq.read_metadata(f)
                else:
                    json.loads(f.read_text(encoding="utf-8"))
            except Exception as err:  # whatever a damaged file raises
                why = "missing" if not f.exists() else type(err).__name__
                out[rid] = f"{rel}/{name}: {why}"
                break
    return out
