"""``compute_run_metrics``: every metric of one run from its traces, as a flat dict.

Pure: it reads only the data frames and the geometry it is given (no SUMO, no files), so the
time loop can call it at the end of a run and analysis can call it again on stored runs.
The definitions are in the docstrings of :mod:`.decision`, :mod:`.conflict`,
:mod:`.encounters` (the conflict events of paths that meet: ``min_pet`` and the per-type
fields), :mod:`.manoeuvre` and :mod:`.control` (``control_lost``); ``went_into_conflict`` =
went and (min PET < ``pet_critical`` or a footprint collision).
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd

from drivermodel.io import read_json, read_parquet, read_toml
from drivermodel.metrics.conflict import FoeConflict, foe_conflict, occupancy
from drivermodel.metrics.control import control_lost_metrics
from drivermodel.metrics.decision import decision_metrics
from drivermodel.metrics.encounters import conflict_events, event_summary
from drivermodel.metrics.manoeuvre import manoeuvre_metrics
from drivermodel.metrics.params import MetricParams
from drivermodel.metrics.road import road_geometry
from drivermodel.metrics.tracks import Track, ego_track, foe_tracks

#: columns that are text, or flags; every other column is read as a number
_TEXT = ("phase", "gap_foe", "judged_foe")
_FLAGS = {"go": False, "right_of_way": True}  # value where a sample has none


def clean_timeseries(timeseries: pd.DataFrame) -> pd.DataFrame:
    """The time series sorted by time with numbers as floats (None -> nan) and flags as bools.

    Samples without an ego pose (e.g. after the ego was handed back to SUMO, where a column
    may be empty) are dropped, so the footprint track interpolates over real poses only.
    """
    ts = timeseries.sort_values("t").reset_index(drop=True).copy()
    for col in ts.columns:
        if col in _TEXT:
            ts[col] = ts[col].fillna("").astype(str)
        elif col in _FLAGS:
            ts[col] = ts[col].astype(object).where(ts[col].notna(), _FLAGS[col]).astype(bool)
        elif ts[col].dtype == object or ts[col].dtype == bool:
            ts[col] = pd.to_numeric(ts[col], errors="coerce").astype(float)
    pose = [c for c in ("x", "y", "psi", "speed") if c in ts.columns]
    return ts.dropna(subset=pose).reset_index(drop=True)


def zone_polygons(geometry: dict) -> dict[str, np.ndarray]:
    """Conflict zone id -> its polygon (M, 2) [m], from ``geometry.json``."""
    return {
        str(z["id"]): np.asarray(z["polygon"], dtype=float)
        for z in geometry.get("conflict_zones") or []
    }


def foe_conflicts(
    timeseries: pd.DataFrame,
    foes: pd.DataFrame,
    geometry: dict,
    ego_length: float,
    ego_width: float,
    params: MetricParams | None = None,
    *,
    cleaned: bool = False,
) -> tuple[Track, dict[str, list[tuple[float, float]]], list[FoeConflict]]:
    """The ego track, its occupancy of each conflict zone, and the conflict measures per foe.

    ``cleaned``: ``timeseries`` is already ``clean_timeseries``'s output (not cleaned again).
    """
    p = params or MetricParams()
    if not cleaned:
        timeseries = clean_timeseries(timeseries)
    ego = ego_track(timeseries, ego_length, ego_width)
    zones = zone_polygons(geometry)
    ego_occ = {z: occupancy(ego, poly, p.bisect_tol) for z, poly in zones.items()}
    phase = timeseries["phase"].astype(str).to_numpy()
    moving = np.flatnonzero((phase != "waiting") & (phase != "approaching"))  # from the go
    moving_from = float(ego.t[moving[0]]) if len(moving) else np.inf
    out = [foe_conflict(ego, f, zones, ego_occ, moving_from, p) for f in foe_tracks(foes)]
    return ego, ego_occ, out


def conflict_table(conflicts: list[FoeConflict]) -> pd.DataFrame:
    """One row per foe: min_ttc, t_min_ttc, max_drac, collision, pet_<zone>, min_pet, ..."""
    rows = []
    for c in conflicts:
        row = {
            "foe": c.foe,
            "min_ttc": c.min_ttc,
            "t_min_ttc": c.t_min_ttc,
            "max_drac": c.max_drac,
            "collision": c.collision,
            "t_collision": c.t_collision,
            "hard_brakes": c.hard_brakes,
            "min_accel": c.min_accel,
        }
        row |= {f"pet_{z}": v for z, v in c.pet.items()}
        row["min_pet"] = min(c.pet.values(), default=np.inf)
        rows.append(row)
    return pd.DataFrame(rows)


def foe_movements(foes: pd.DataFrame) -> dict[str, str]:
    """Foe id -> its movement (``foes.parquet``'s ``movement``; "" where not recorded)."""
    if foes.empty or "movement" not in foes.columns:
        return {}
    first = foes.dropna(subset=["movement"]).groupby("id", sort=True)["movement"].first()
    return {str(k): str(v) for k, v in first.items()}


def compute_run_metrics(
    timeseries: pd.DataFrame,
    foes: pd.DataFrame,
    geometry: dict,
    ego_length: float,
    ego_width: float,
    params: MetricParams | None = None,
) -> dict[str, float | bool | int]:
    """All decision, conflict and manoeuvre metrics of one run.

    ``timeseries`` and ``foes`` follow the run-folder contract (``timeseries.parquet``,
    ``foes.parquet``), ``geometry`` is ``geometry.json``; ``ego_length``, ``ego_width`` [m].
    Values are floats (nan = not applicable, inf = never happened, e.g. no TTC), bools or ints.
    """
    return run_metrics_and_conflicts(timeseries, foes, geometry, ego_length, ego_width, params)[0]


def run_metrics_and_conflicts(
    timeseries: pd.DataFrame,
    foes: pd.DataFrame,
    geometry: dict,
    ego_length: float,
    ego_width: float,
    params: MetricParams | None = None,
) -> tuple[dict[str, float | bool | int], pd.DataFrame]:
    """:func:`compute_run_metrics` and the run's conflict events (``conflicts.parquet``,
    :func:`drivermodel.metrics.encounters.conflict_events`)."""
    p = params or MetricParams()
    ts = clean_timeseries(timeseries)
    out: dict[str, float | bool | int] = {}
    out |= decision_metrics(ts, foes, geometry, p)
    ego, ego_occ, conflicts = foe_conflicts(
        ts, foes, geometry, ego_length, ego_width, p, cleaned=True
    )

    zones = list(ego_occ)
    for z in zones:
        out[f"pet_{z}"] = float(min((c.pet[z] for c in conflicts), default=np.inf))
        out[f"ego_entered_{z}"] = bool(ego_occ[z])
    ego_accel = ts["accel"].to_numpy(float) if "accel" in ts.columns else None
    events = conflict_events(
        ego, foe_tracks(foes), foe_movements(foes), zone_polygons(geometry), p, ego_accel
    )
    out |= event_summary(events)  # min_pet: over the crossing and merge events
    out["min_ttc"] = float(min((c.min_ttc for c in conflicts), default=np.inf))
    out["max_drac"] = float(max((c.max_drac for c in conflicts), default=0.0))
    collided = [c for c in conflicts if c.collision]
    out["collision_footprint"] = bool(collided)
    out["t_collision_footprint"] = float(min((c.t_collision for c in collided), default=np.nan))
    out["foe_hard_brakes"] = int(sum(c.hard_brakes for c in conflicts))
    accels = [c.min_accel for c in conflicts if np.isfinite(c.min_accel)]
    out["foe_min_accel"] = float(min(accels)) if accels else np.nan
    out["went_into_conflict"] = bool(
        out["went"] and (out["min_pet"] < p.pet_critical or out["collision_footprint"])
    )
    out |= manoeuvre_metrics(ts, ego, geometry, p)
    out |= control_lost_metrics(ts, ego, geometry, ego_width, p)
    return out, events


def metrics_from_run_dir(
    run_dir: str | Path, params: MetricParams | None = None
) -> dict[str, float | bool | int]:
    """:func:`compute_run_metrics` of a stored run folder, reading only its files.

    Where ``geometry.json`` lacks the road facts of the encroachment metrics (lane widths,
    opposing lanes, junction outline), they are read from the network named in the run's
    resolved ``scenario.toml`` (:func:`drivermodel.metrics.road.road_geometry`).
    """
    run_dir = Path(run_dir)
    summary = read_json(run_dir / "summary.json", "run summary")
    geometry = read_json(run_dir / "geometry.json", "run geometry")
    if not {"lane_widths", "opposing_lanes"} <= set(geometry) and "exit_edge" in geometry:
        scenario = read_toml(run_dir / "scenario.toml", "resolved scenario")
        net = Path(scenario["network"]["net_file"])
        if net.is_file():
            road = road_geometry(net, scenario["ego"]["approach"], geometry["exit_edge"])
            geometry = road | geometry
    return compute_run_metrics(
        read_parquet(run_dir / "timeseries.parquet", "run trace"),
        read_parquet(run_dir / "foes.parquet", "run trace"),
        geometry,
        float(summary["ego_length"]),
        float(summary["ego_width"]),
        params,
    )
