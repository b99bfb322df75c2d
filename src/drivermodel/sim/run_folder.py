"""The one writer of a run folder.

A run folder (``<runs>/<run_id>/``) holds ``scenario.toml`` (resolved), ``timeseries.parquet``,
``foes.parquet``, ``geometry.json``, ``summary.json``, SUMO's own outputs in ``sumo/`` and, for
a failed run, ``error.txt``. It is written into a temporary folder beside it
(``.<run_id>.tmp-<pid>``) and renamed into place by ``publish``, so a run's folder is either
complete or absent. Both a run that fails inside (``sim.run``) and one that could not even
produce its own folder (``batch``: it raised, its worker died) are written here.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import uuid
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from drivermodel.errors import InputError

if TYPE_CHECKING:
    import pandas as pd

    from drivermodel.scenario import Scenario

TEMP_MARK = ".tmp-"  # in the name of a run folder still being written
OLD_MARK = ".old-"  # in the name of a replaced run folder being removed

#: a run id, which names its run folder: what ``Scenario.run_id`` makes
#: (``<name>-s<seed>-<digest>``), a plain file name (no ``/``, never ``.``, ``..`` or hidden)
RUN_ID_RE = re.compile(r"[A-Za-z0-9][A-Za-z0-9_.+-]{0,199}")
RUN_ID_RULE = (
    "a run id as drivermodel batch writes it: a plain name of 1-200 characters "
    "A-Z a-z 0-9 _ . + -, not starting with . _ + or - (a folder inside runs/)"
)
#: the folder of a batch holding its run folders
RUNS_DIR = "runs"


def check_run_id(value: Any, file: str | Path | None, field: str = "run_id") -> str:
    """``value`` if it is a plain run id (:data:`RUN_ID_RE`), else an :class:`InputError`
    naming ``file`` and ``field``. Every run id read from a batch folder (its plan, its summary
    table) passes here before it names a path, so none reaches outside the folder."""
    if isinstance(value, str) and RUN_ID_RE.fullmatch(value):
        return value
    raise InputError(file, field, value, RUN_ID_RULE)


def batch_run_dir(
    batch_dir: str | Path, run_id: Any, file: str | Path | None = None, field: str = "run_id"
) -> Path:
    """The run folder of ``run_id`` in a batch folder, ``<batch_dir>/runs/<run_id>``; the id is
    checked by :func:`check_run_id` (``file``, default the batch folder, names its source)."""
    batch_dir = Path(batch_dir)
    return (
        batch_dir / RUNS_DIR / check_run_id(run_id, file if file is not None else batch_dir, field)
    )


def jsonable(v: Any) -> Any:
    """``v`` with numpy scalars as Python ones and NaN as None (inf stays: JSON "Infinity")."""
    if isinstance(v, float | np.floating):
        v = float(v)
        return None if math.isnan(v) else v
    if isinstance(v, np.integer):
        return int(v)
    if isinstance(v, np.bool_):
        return bool(v)
    if isinstance(v, dict):
        return {k: jsonable(x) for k, x in v.items()}
    if isinstance(v, list | tuple):
        return [jsonable(x) for x in v]
    return v


def base_summary(scenario: Scenario) -> dict[str, Any]:
    """The fields every run's summary starts with, whatever happened to it."""
    return {
        "run_id": scenario.run_id(),
        "scenario": scenario.name,
        "seed": scenario.run.seed,
        "driver": scenario.driver.name,
    }


def failure_summary(scenario: Scenario, message: str) -> dict[str, Any]:
    """The summary of a failed run: status "failed" and the message's first line."""
    return {
        **base_summary(scenario),
        "status": "failed",
        "message": message.splitlines()[0][:500] if message else "failed",
    }


class RunFolder:
    """A run folder being written: ``work`` until ``publish`` moves it to ``final``."""

    def __init__(self, runs_dir: Path, scenario: Scenario, tag: str | None = None) -> None:
        """``tag`` names the temporary folder (default: this process's id; a folder left by
        an earlier attempt of this process is replaced)."""
        runs_dir.mkdir(parents=True, exist_ok=True)
        run_id = scenario.run_id()
        self.final = runs_dir / run_id
        self.work = runs_dir / f".{run_id}{TEMP_MARK}{tag or os.getpid()}"
        if self.work.exists():
            shutil.rmtree(self.work)
        self.work.mkdir()
        (self.work / "scenario.toml").write_text(scenario.to_toml())

    @property
    def sumo_dir(self) -> Path:
        """Where SUMO writes its own outputs (created)."""
        d = self.work / "sumo"
        d.mkdir(exist_ok=True)
        return d

    def write_traces(self, ts: pd.DataFrame, foes: pd.DataFrame, geometry: dict) -> None:
        ts.to_parquet(self.work / "timeseries.parquet", index=False)
        foes.to_parquet(self.work / "foes.parquet", index=False)
        (self.work / "geometry.json").write_text(json.dumps(geometry))

    def write_error(self, detail: str) -> None:
        (self.work / "error.txt").write_text(detail)

    def publish(self, summary: dict[str, Any]) -> dict[str, Any]:
        """Write ``summary.json`` and move the folder into place; returns the summary as
        written (JSON types)."""
        summary = jsonable(summary)
        (self.work / "summary.json").write_text(json.dumps(summary, indent=2, sort_keys=True))
        publish_run_folder(self.work, self.final)
        return summary

    def discard(self) -> None:
        shutil.rmtree(self.work, ignore_errors=True)


def write_failed_run(
    runs_dir: Path, scenario: Scenario, message: str, detail: str = ""
) -> dict[str, Any]:
    """Record a run that could not even produce its own folder (it raised, its worker died):
    the resolved scenario, ``summary.json`` with status "failed" and the one-line message,
    and ``error.txt`` with the detail (e.g. a traceback). Written atomically."""
    folder = RunFolder(runs_dir, scenario, tag=f"{os.getpid()}-{uuid.uuid4().hex[:8]}")
    folder.write_error(detail or message)
    return folder.publish(failure_summary(scenario, message))


def publish_run_folder(work: Path, final: Path) -> None:
    """Move a completely written run folder ``work`` into place at ``final`` (same parent).

    Renames are atomic within a file system, so a reader sees the old folder or the new one,
    never a half-written one; an existing ``final`` is set aside first and then removed.
    """
    if final.exists():
        trash = final.parent / f".{final.name}{OLD_MARK}{uuid.uuid4().hex[:8]}"
        os.replace(final, trash)
        os.replace(work, final)
        shutil.rmtree(trash, ignore_errors=True)
    else:
        os.replace(work, final)
