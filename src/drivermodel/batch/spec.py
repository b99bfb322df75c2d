"""Batch files: a base scenario plus a grid (or an explicit list) of overrides, and seeds.

A batch file is TOML::

    [batch]
    name = "demo"                        # results go to results/<name>/ by default
    scenario = "../allway_stop.toml"     # the base scenario, relative to this file
    seeds = [1, 2, 3]                    # or: n_seeds = 3 (seeds 0, 1, 2), first_seed = 0

    [set]                                # overrides applied to every run
    "run.duration" = 40.0

    [grid]                               # the product of every axis; dotted scenario paths
    "demand.scale" = [1.0, 1.5]
    "network.variant" = ["allway_stop", "priority"]

    [levels.phenotype]                   # a named axis whose levels are sets of overrides;
    conservative = { "driver.params.critical_gap" = 8.0 }   # its column in the summary
    aggressive = { "driver.params.critical_gap" = 4.5 }     # table is "phenotype"

and optionally ``[report.thresholds]`` (thresholds of ``drivermodel report``, validated here:
:mod:`drivermodel.metrics.thresholds`); or, instead of ``[grid]``/``[levels]``, an explicit
list ``[[runs]]`` of override tables (each may carry ``labels = { phenotype = "x" }``).
Keys may be written dotted and quoted, or as nested tables (``[grid.demand] scale =
[...]``); ``"driver.params" = {}`` in ``[set]`` clears the base scenario's table (to switch
drivers). Every run is resolved with
:func:`drivermodel.scenario.scenario_from_dict` before anything runs, so a bad value fails the
whole batch at once with the usual one-line :class:`~drivermodel.errors.InputError`.

Paths in overrides (``network.net_file``, ``driver.params.phenotype``) are relative to the base
scenario, like the paths in it. Axis names are columns of the summary table: the bookkeeping
and result columns of a run (``RESERVED``, e.g. ``status``, ``run_id``) cannot be axis names.
A batch of more than ``MAX_RUNS`` runs (cells x seeds, counted before anything is expanded)
is refused unless ``allow_large`` (``drivermodel batch --allow-large``), and never more than
``MAX_RUNS_LARGE``.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from drivermodel.errors import InputError, unknown_field
from drivermodel.io import read_toml
from drivermodel.scenario import NAME_RE, NAME_RULE, Scenario, scenario_from_dict

_TOP = {"batch", "set", "grid", "levels", "runs", "report"}
_BATCH = {"name", "scenario", "seeds", "n_seeds", "first_seed", "description"}

#: runs in a batch (cells x seeds) accepted without ``allow_large``, and with it
MAX_RUNS = 10_000
MAX_RUNS_LARGE = 1_000_000

#: summary-table columns that a batch axis may not be named (a label would overwrite them):
#: the store's bookkeeping and the run's own result fields (``drivermodel.sim.run``)
RESERVED = frozenset(
    {
        "run_id", "status", "message", "run_dir", "scenario", "seed", "driver", "network",
        "end_reason", "sim_time_s", "n_traffic_steps", "went", "t_arrive", "t_go",
        "wait_time", "decision_time", "accepted_gap_tta", "accepted_gap_distance",
        "n_rejected_gaps", "collision_sumo", "n_collisions_all", "ego_final_edge",
        "ego_on_exit_edge", "max_abs_lateral_offset", "ego_length", "ego_width",
        "timers_s", "loop_wall_time_s", "wall_time_s", "metrics_error", "t_collision_sumo",
        "control_lost_reason", "collision", "collision_source", "collision_phase",
        "t_collision",
    }
)  # fmt: skip


@dataclass(frozen=True)
class RunSpec:
    """One run of a batch: its resolved scenario and the batch-level labels of its cell."""

    run_id: str
    scenario: Scenario
    labels: dict[str, Any] = field(default_factory=dict)  # axis name -> level / value
    overrides: dict[str, Any] = field(default_factory=dict)  # dotted path -> value


@dataclass(frozen=True)
class Batch:
    """A validated, expanded batch file."""

    name: str
    file: Path
    base: Path  # the base scenario file
    runs: tuple[RunSpec, ...]
    axes: tuple[str, ...]  # label columns, in file order


def _flatten(
    table: dict[str, Any], prefix: str = "", leaf=lambda v: not isinstance(v, dict) or not v
):
    """Dotted paths of a nested table down to its leaves (an empty table is a leaf: it
    replaces the scenario's table, e.g. ``"driver.params" = {}`` clears the base's)."""
    out: dict[str, Any] = {}
    for k, v in table.items():
        key = f"{prefix}{k}"
        if leaf(v):
            out[key] = v
        else:
            out |= _flatten(v, key + ".", leaf)
    return out


def _seeds(file: Path, b: dict[str, Any]) -> list[int] | None:
    if "seeds" in b and ("n_seeds" in b or "first_seed" in b):
        raise InputError(file, "batch.seeds", b["seeds"], "give seeds or n_seeds, not both")
    if "seeds" in b:
        seeds = b["seeds"]
        ok = isinstance(seeds, list) and seeds and all(type(s) is int and s >= 0 for s in seeds)
        if not ok:
            raise InputError(file, "batch.seeds", seeds, "a non-empty list of integers >= 0")
        if len(set(seeds)) != len(seeds):
            raise InputError(file, "batch.seeds", seeds, "distinct seeds")
        return list(seeds)
    if "n_seeds" in b:
        n, first = b["n_seeds"], b.get("first_seed", 0)
        if type(n) is not int or n < 1:
            raise InputError(file, "batch.n_seeds", n, "an integer >= 1")
        if n > MAX_RUNS_LARGE:
            raise InputError(file, "batch.n_seeds", n, f"at most {MAX_RUNS_LARGE} seeds")
        if type(first) is not int or first < 0 or first + n > 2**31:
            raise InputError(file, "batch.first_seed", first, "an integer >= 0, seeds < 2**31")
        return list(range(first, first + n))
    if "first_seed" in b:
        raise InputError(
            file, "batch.first_seed", b["first_seed"], "only with n_seeds (seeds first_seed...)"
        )
    return None


Cell = tuple[dict[str, Any], dict[str, Any], dict[str, str]]


def _check_axis(file: Path, where: str, name: str) -> None:
    if name in RESERVED:
        raise InputError(
            file,
            where,
            name,
            "an axis name that is not a column of the summary table "
            f"(reserved: {', '.join(sorted(RESERVED))})",
        )


def _cells(file: Path, data: dict[str, Any], n_seeds: int, allow_large: bool) -> list[Cell]:
    """(labels, overrides, origin of each override in the file) of every cell; the number of
    runs (cells x ``n_seeds``) is checked against the limits before any cell is made."""
    if "runs" in data:
        if "grid" in data or "levels" in data:
            raise InputError(file, "runs", "[[runs]]", "either [[runs]] or [grid]/[levels]")
        runs = data["runs"]
        if not isinstance(runs, list) or not runs or not all(isinstance(r, dict) for r in runs):
            raise InputError(file, "runs", runs, "a non-empty array of tables [[runs]]")
        _check_size(file, "runs", len(runs) * n_seeds, allow_large)
        cells = []
        for i, run in enumerate(runs):
            run = dict(run)
            labels = run.pop("labels", {})
            if not isinstance(labels, dict):
                raise InputError(file, f"runs[{i}].labels", labels, "a table of label = value")
            for key in labels:
                _check_axis(file, f"runs[{i}].labels", key)
            ov = _flatten(run)
            cells.append((labels, ov, {k: f"runs[{i}].{k}" for k in ov}))
        return cells
    axes: list[tuple[str, list[tuple[Any, dict[str, Any], dict[str, str]]]]] = []
    grid = data.get("grid", {})
    if not isinstance(grid, dict):
        raise InputError(file, "grid", grid, "a table of dotted.path = [values]")
    for path, values in _flatten(grid, leaf=lambda v: not isinstance(v, dict) or not v).items():
        if not isinstance(values, list) or not values:
            raise InputError(file, f"grid.{path}", values, "a non-empty list of values")
        name = path.rsplit(".", 1)[-1]
        _check_axis(file, f"grid.{path}", name)
        axes.append((name, [(v, {path: v}, {path: f"grid.{path}"}) for v in values]))
    levels = data.get("levels", {})
    if not isinstance(levels, dict):
        raise InputError(file, "levels", levels, "tables [levels.<axis>] of level = {overrides}")
    for axis, table in levels.items():
        ok = isinstance(table, dict) and table and all(isinstance(v, dict) for v in table.values())
        if not ok:
            accepted = "a table of level = { dotted.path = value, ... }"
            raise InputError(file, f"levels.{axis}", table, accepted)
        _check_axis(file, f"levels.{axis}", axis)
        cell = []
        for lv, ov in table.items():
            ov = _flatten(ov)
            cell.append((lv, ov, {k: f"levels.{axis}.{lv}.{k}" for k in ov}))
        axes.append((axis, cell))
    names = [a[0] for a in axes]
    for n in names:
        if names.count(n) > 1:
            raise InputError(file, "grid", n, f"distinct axis names (two axes are called {n!r})")
    _check_size(file, "grid", math.prod(len(a[1]) for a in axes) * n_seeds, allow_large)
    cells = []
    for combo in itertools.product(*(a[1] for a in axes)):
        labels, overrides, origins = {}, {}, {}
        for (name, _), (level, ov, org) in zip(axes, combo, strict=True):
            labels[name] = level
            overrides |= ov
            origins |= org
        cells.append((labels, overrides, origins))
    return cells


def _check_size(file: Path, where: str, n: int, allow_large: bool) -> None:
    limit = MAX_RUNS_LARGE if allow_large else MAX_RUNS
    if n > limit:
        more = "" if allow_large else f" (up to {MAX_RUNS_LARGE} with --allow-large)"
        raise InputError(file, where, f"{n} runs", f"at most {limit} runs per batch{more}")


def load_batch(
    path: str | Path, seeds: list[int] | None = None, allow_large: bool = False
) -> Batch:
    """Read, validate and expand a batch file. Raises :class:`InputError` on any bad input.

    ``seeds`` replaces the file's seeds (e.g. for a quick or a larger run of the same grid);
    ``allow_large`` lifts the limit of ``MAX_RUNS`` runs to ``MAX_RUNS_LARGE``.
    """
    file = Path(path)
    data = read_toml(file, "batch file")
    for key in data:
        if key not in _TOP:
            accepted = unknown_field(key, _TOP).replace("not a known field", "not a section")
            raise InputError(file, key, data[key], accepted)
    b = data.get("batch")
    if not isinstance(b, dict):
        raise InputError(file, "batch", b, "a [batch] table with name and scenario")
    for key in b:
        if key not in _BATCH:
            raise InputError(file, f"batch.{key}", b[key], unknown_field(key, _BATCH, "batch"))
    _check_report(file, data.get("report"))
    name = b.get("name", file.stem)
    if not isinstance(name, str) or not NAME_RE.fullmatch(name):
        raise InputError(file, "batch.name", name, NAME_RULE)
    if not isinstance(b.get("scenario"), str) or "\x00" in b["scenario"]:
        raise InputError(file, "batch.scenario", b.get("scenario"), "the base scenario's path")
    base = (file.resolve().parent / b["scenario"]).resolve()
    try:
        base_data = read_toml(base, "scenario file")
    except InputError as err:
        if err.file != str(base) or err.field:  # inside the base scenario: its own error
            raise
        raise InputError(file, "batch.scenario", b["scenario"], err.accepted) from None
    fixed = data.get("set", {})
    if not isinstance(fixed, dict):
        raise InputError(file, "set", fixed, "a table of dotted.path = value")
    fixed = _flatten(fixed)
    seeds = _seeds(file, b) if seeds is None else _seeds(file, {"seeds": list(seeds)})

    runs: list[RunSpec] = []
    seen: dict[str, int] = {}
    n_seeds = len(seeds) if seeds is not None else 1
    for labels, overrides, origins in _cells(file, data, n_seeds, allow_large):
        if seeds is not None and "run.seed" in overrides:
            accepted = "no run.seed where [batch] gives seeds"
            raise InputError(file, origins["run.seed"], overrides["run.seed"], accepted)
        for seed in seeds if seeds is not None else [None]:
            ov = fixed | overrides | ({"run.seed": seed} if seed is not None else {})
            try:
                scenario = scenario_from_dict(base_data, source=base, overrides=ov)
            except InputError as err:
                # a bad override is the batch file's fault; a bad base value the scenario's
                origin = _origin(err.field, fixed, origins)
                if origin is None:
                    raise
                raise InputError(file, origin, err.value, err.accepted) from None
            run_id = scenario.run_id()
            if run_id in seen:
                accepted = f"distinct runs (run {run_id} appears twice)"
                raise InputError(file, "grid" if "runs" not in data else "runs", labels, accepted)
            seen[run_id] = len(runs)
            runs.append(RunSpec(run_id, scenario, dict(labels), ov))
    axes = tuple(dict.fromkeys(k for r in runs for k in r.labels))
    return Batch(name=name, file=file, base=base, runs=tuple(runs), axes=axes)


def _check_report(file: Path, report: Any) -> None:
    """``[report]`` of a batch file: ``[report.thresholds]`` for ``drivermodel report``
    (:mod:`drivermodel.metrics.thresholds`), validated here so a bad one fails before any run."""
    if report is None:
        return
    from drivermodel.metrics.thresholds import thresholds_from

    if not isinstance(report, dict):
        raise InputError(file, "report", report, "a table [report.thresholds]")
    for key in report:
        if key != "thresholds":
            raise InputError(
                file, f"report.{key}", report[key], "not a field of report (thresholds)"
            )
    thresholds_from(report.get("thresholds"), file)


def _origin(field_: str, fixed: dict[str, Any], origins: dict[str, str]) -> str | None:
    """Where in the batch file a bad scenario field came from, if it came from the batch."""

    def related(key: str) -> bool:  # the bad field is the override, inside it, or above it
        return field_ == key or field_.startswith(key + ".") or key.startswith(field_ + ".")

    for key, origin in origins.items():
        if related(key):
            return origin
    for key in fixed:
        if related(key):
            return f"set.{key}"
    if field_ == "run.seed":
        return "batch.seeds"
    return None
