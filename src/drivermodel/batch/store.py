"""The result store of a batch: one folder per run, their status, and the summary table.

Layout of a batch's output folder::

    <out>/batch.toml          a copy of the batch file
    <out>/plan.json           run id -> labels and overrides, in batch order
    <out>/runs/<run_id>/      one run folder each (see :mod:`drivermodel.sim.run`)
    <out>/summary.parquet     one row per run of the batch (and summary.csv)

A run folder is written in a temporary folder beside its final place and renamed into place
(``os.replace``), so it is either complete or absent; a folder whose ``summary.json`` says
"ok" or "collision" is finished and never recomputed, "failed" is recomputed on request.
"""

from __future__ import annotations

import json
import os
import shutil
import uuid
from pathlib import Path
from typing import Any

import pandas as pd

#: statuses of finished runs (a collision is a result, not an error)
FINISHED = ("ok", "collision")


def run_status(runs_dir: Path, run_id: str) -> str | None:
    """The recorded status of a run, or None if it has no (readable) run folder."""
    try:
        return json.loads((runs_dir / run_id / "summary.json").read_text()).get("status")
    except (OSError, ValueError):
        return None


def clean_stale(runs_dir: Path) -> list[str]:
    """Remove temporary folders left by an interrupted batch (hidden ``.*tmp-*``/``.*old-*``).

    Only safe while no other batch writes into the same store.
    """
    removed = []
    if not runs_dir.is_dir():
        return removed
    for p in runs_dir.iterdir():
        if p.name.startswith(".") and (".tmp-" in p.name or ".old-" in p.name):
            shutil.rmtree(p, ignore_errors=True)
            removed.append(p.name)
    return removed


#: a key that ``drivermodel.metrics.compute_run_metrics`` always returns
_METRIC_KEY = "swing_width"


def ensure_metrics(run_dir: Path, summary: dict[str, Any]) -> dict[str, Any]:
    """The run's metrics: from its summary if the run computed them, else from (or written
    to) ``metrics.json`` beside it, computed from the run's files. ``{}`` for unfinished
    runs; ``{"metrics_error": message}`` if the files cannot be read."""
    if summary.get("status") not in FINISHED or _METRIC_KEY in summary:
        return {}
    path = run_dir / "metrics.json"
    try:
        return json.loads(path.read_text())
    except (OSError, ValueError):
        pass
    from drivermodel.metrics import metrics_from_run_dir

    try:
        metrics = metrics_from_run_dir(run_dir)
    except Exception as err:  # a broken run folder must not break the table
        return {"metrics_error": f"{type(err).__name__}: {err}".splitlines()[0]}
    # non-finite values as JSON null/strings would be ambiguous: keep them as floats
    tmp = run_dir / f".metrics.json.tmp-{uuid.uuid4().hex[:8]}"
    tmp.write_text(json.dumps(metrics, allow_nan=True))
    os.replace(tmp, path)
    return metrics


def _flat(summary: dict[str, Any], prefix: str = "") -> dict[str, Any]:
    out: dict[str, Any] = {}
    for k, v in summary.items():
        if isinstance(v, dict):
            out |= _flat(v, f"{prefix}{k}.")
        elif isinstance(v, list):
            out[f"{prefix}{k}"] = json.dumps(v)
        else:
            out[f"{prefix}{k}"] = v
    return out


def summary_table(out: Path, plan: list[dict[str, Any]]) -> pd.DataFrame:
    """One row per planned run: its labels, then its ``summary.json`` (nested keys dotted) and
    its metrics (see :func:`ensure_metrics`).

    Batch labels (e.g. a ``phenotype`` level of the batch) take precedence over a summary
    field of the same name; runs without a folder yet get status "missing".
    """
    rows = []
    for entry in plan:
        run_id = entry["run_id"]
        path = out / "runs" / run_id / "summary.json"
        try:
            raw = json.loads(path.read_text())
        except (OSError, ValueError):
            raw = {"run_id": run_id, "status": "missing"}
        metrics = ensure_metrics(path.parent, raw)
        # the run's own values first; ours where it has none (JSON has no inf: a run's
        # summary may hold null for "never", which our metrics keep as inf)
        summary = _flat(raw | {k: v for k, v in metrics.items() if raw.get(k) is None})
        rows.append({"run_id": run_id, **summary, **entry["labels"], "run_dir": f"runs/{run_id}"})
    df = pd.DataFrame(rows)
    for col in df.columns:
        # a column mixing numbers and None/str would not round-trip through Parquet
        if df[col].dtype == object:
            kinds = {type(v) for v in df[col] if v is not None and v == v}
            if str in kinds and len(kinds) > 1:
                df[col] = [None if v is None else str(v) for v in df[col]]
            elif kinds and kinds <= {int, float}:
                df[col] = pd.to_numeric(df[col])
    return df


def write_summary(out: Path, plan: list[dict[str, Any]]) -> pd.DataFrame:
    """Write ``summary.parquet`` and ``summary.csv`` of a batch; returns the table."""
    df = summary_table(out, plan)
    df.to_parquet(out / "summary.parquet", index=False)
    df.to_csv(out / "summary.csv", index=False)
    return df
