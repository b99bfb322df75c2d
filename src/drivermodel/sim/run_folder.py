"""The one writer of a run folder.

A run folder (``<runs>/<run_id>/``) holds ``scenario.toml`` (resolved), ``timeseries.parquet``,
``foes.parquet``, ``geometry.json``, ``conflicts.parquet`` (the conflict events,
``metrics.encounters``), ``summary.json``, SUMO's own outputs in ``sumo/`` and, for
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


#: every field of a run's summary (``summary.json``) and its kind: "text", "int", "number"
#: (an int or a float; inf = never), "bool", "list" or "table" (nested, dotted in the summary
#: table); any field may be null (not applicable, or a failed run). The one list of them: the
#: batch store and the report check what they read against it, and a batch axis may not be
#: named after one (``drivermodel.batch.store.RESERVED``).
SUMMARY_FIELDS: dict[str, str] = {
    # every run (base_summary, failure_summary)
    "run_id": "text", "scenario": "text", "seed": "int", "driver": "text", "status": "text",
    "message": "text",
    # a run that ran (sim.run)
    "end_reason": "text", "network": "text", "sim_time_s": "number", "n_traffic_steps": "int",
    "went": "bool", "t_arrive": "number", "t_go": "number", "wait_time": "number",
    "decision_time": "number", "accepted_gap_tta": "number", "accepted_gap_distance": "number",
    "n_rejected_gaps": "int", "collision_sumo": "bool", "n_collisions_all": "int",
    "ego_final_edge": "text", "ego_on_exit_edge": "bool", "max_abs_lateral_offset": "number",
    "ego_length": "number", "ego_width": "number", "timers_s": "table",
    "loop_wall_time_s": "number", "wall_time_s": "number",
    # the driver it was given (the drivers' summary(); see LABEL_FIELDS)
    "phenotype": "text", "coupling": "text", "critical_gap": "number", "k_couple": "number",
    "preset": "text", "target_form": "text",
    # the coupled driver's results
    "n_qp_fallback": "int", "n_regrips": "int", "time_at_max_intensity": "number",
    "t_first_conflict": "number", "go_on_first_gap": "bool", "left_turn_muscles": "list",
    # the measures (metrics.compute_run_metrics; and ZONE_FIELDS per conflict zone)
    "rejected_gaps": "int", "accepted_gap_yielding": "bool", "went_while_unsafe": "bool",
    "went_without_priority": "bool", "stall": "bool", "t_turn": "number",
    "wait_after_turn": "number", "stall_after_turn": "bool", "min_pet": "number",
    "min_ttc": "number", "max_drac": "number", "collision_footprint": "bool",
    "t_collision_footprint": "number", "foe_hard_brakes": "int", "foe_min_accel": "number",
    "went_into_conflict": "bool", "swing_width": "number", "swing_out": "number",
    "swing_in": "number", "opposing_encroachment": "number", "opposing_time": "number",
    "offroad_distance": "number", "offroad_time": "number", "turn_duration": "number",
    "peak_lat_acc": "number", "peak_lat_jerk": "number", "peak_wheel_rate": "number",
    "muscle_effort": "number", "peak_activation": "number", "time_saturated": "number",
    # whether the run kept the car (metrics.control) and the one collision answer
    "control_lost": "bool", "control_lost_time": "number", "control_lost_reason": "text",
    "control_lost_time_lane": "number", "control_lost_time_offroad": "number",
    "control_lost_time_qp_infeasible": "number", "lane_excess_max": "number",
    "qp_fallback_longest": "number", "collision": "bool", "collision_source": "text",
    "collision_phase": "text", "t_collision": "number", "t_collision_sumo": "number",
    # the conflict events of paths that meet, by SSAM's type (metrics.encounters)
    "min_pet_crossing": "number", "min_pet_merge": "number", "min_ttc_crossing": "number",
    "min_ttc_merge": "number", "min_ttc_rear_end": "number", "max_drac_crossing": "number",
    "max_drac_merge": "number", "max_drac_rear_end": "number", "n_conflicts_crossing": "int",
    "n_conflicts_merge": "int", "n_conflicts_rear_end": "int", "min_ttc_path": "number",
    "max_drac_path": "number",
}  # fmt: skip
#: the summary fields of each conflict zone, ``<prefix><zone id>``, and their kinds
ZONE_FIELDS: dict[str, str] = {"pet_": "number", "ego_entered_": "bool"}
#: the status the batch store gives a run whose summary holds a value of the wrong kind
#: (:func:`wrong_field`): neither finished nor failed, listed as damaged by the report
DAMAGED = "damaged"
#: the fields that describe the driver a run was given rather than what it did: a batch axis
#: of that name (``[levels.phenotype]``, a grid of ``driver.params.critical_gap``) labels the
#: same thing, and its label takes their place in the summary table
LABEL_FIELDS = frozenset({"phenotype", "coupling", "critical_gap", "k_couple", "preset",
                          "target_form"})  # fmt: skip


def field_kind(name: str) -> str | None:
    """The kind of a summary field (dotted ``a.b`` of a "table" field: "number"), else None."""
    if name in SUMMARY_FIELDS:
        return SUMMARY_FIELDS[name]
    for prefix, kind in ZONE_FIELDS.items():
        if name.startswith(prefix) and len(name) > len(prefix):
            return kind
    head, dot, _ = name.partition(".")
    if dot and SUMMARY_FIELDS.get(head) == "table":
        return "number"
    return None


def is_kind(value: Any, kind: str) -> bool:
    """Whether ``value`` is of a summary field's ``kind`` (None, missing, always is)."""
    if value is None:
        return True
    if kind == "bool":
        return isinstance(value, bool | np.bool_)
    if kind == "int":
        return isinstance(value, int | np.integer) and not isinstance(value, bool | np.bool_)
    if kind == "number":
        ok = isinstance(value, int | float | np.integer | np.floating)
        return ok and not isinstance(value, bool | np.bool_)
    if kind == "text":
        return isinstance(value, str)
    return True  # list, table: as the run wrote them


#: what a value of each kind must be, in words
KIND_WORDS = {"bool": "true or false", "int": "a whole number", "number": "a number",
              "text": "a string"}  # fmt: skip


def wrong_field(summary: dict[str, Any]) -> tuple[str, Any, str] | None:
    """The first field of a run's summary whose value is not of its kind (a boolean that is
    a string, a number that is text, ...): (field, value, what it must be); None if all are.
    Nested tables are checked dotted; fields not in :data:`SUMMARY_FIELDS` are not checked."""
    for name, value in summary.items():
        kind = field_kind(name)
        if kind == "table" and isinstance(value, dict):
            bad = wrong_field({f"{name}.{k}": v for k, v in value.items()})
            if bad is not None:
                return bad
        elif kind is not None and kind in KIND_WORDS and not is_kind(value, kind):
            return name, value, KIND_WORDS[kind]
    return None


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
        try:
            (self.work / "scenario.toml").write_text(scenario.to_toml())
        except BaseException as err:  # e.g. a full disk: no temporary folder left behind
            self.discard()
            if isinstance(err, OSError) and not err.filename:
                raise OSError(err.errno, err.strerror or str(err), str(self.work)) from None
            raise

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

    def write_conflicts(self, conflicts: pd.DataFrame) -> None:
        """``conflicts.parquet``: one row per conflict event (``metrics.encounters``)."""
        conflicts.to_parquet(self.work / "conflicts.parquet", index=False)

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
